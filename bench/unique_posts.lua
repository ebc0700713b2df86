-- wrk script for bench/http_bench.py: POST /v1/render, every request its own
-- scene, so that neither the image cache nor single-flight answers for the
-- renderer. The scene file holds @RED@ where the background's red goes; each
-- request puts red + n * 1e-12 there (n counting up from the start given),
-- far below one 8-bit level: the same pixels, another ETag.
--   wrk -t1 -c4 -d5s --latency -s bench/unique_posts.lua URL -- SCENE_FILE RED START
local prefix, suffix, red, n

function init(args)
  local file = assert(io.open(args[1], "rb"))
  local template = file:read("*a")
  file:close()
  prefix, suffix = template:match("^(.-)@RED@(.*)$")
  assert(prefix, "the scene file has no @RED@")
  red, n = tonumber(args[2]), tonumber(args[3])
  wrk.method = "POST"
  wrk.headers["Content-Type"] = "application/json"
end

function request()
  n = n + 1
  return wrk.format(nil, nil, nil, prefix .. string.format("%.17g", red + n * 1e-12) .. suffix)
end
