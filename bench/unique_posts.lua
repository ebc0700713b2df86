-- wrk script for bench/http_bench.py: POST /v1/render, every request its own
-- scene, so that neither the image cache nor single-flight answers for the
-- renderer. The scene file holds @RED@ where the background's red goes; each
-- request puts red + n * 1e-12 there (n counting up from the start given),
-- far below one 8-bit level: the same pixels, another ETag. With "parts" as
-- a fourth argument it also reads each response's Server-Timing and prints
-- the median of render + readback + encode (the worker's parts of those very
-- requests) as "parts_median_ms <ms>".
--   wrk -t1 -c4 -d5s --latency -s bench/unique_posts.lua URL -- SCENE_FILE RED START [parts]
local prefix, suffix, red, n
local threads = {}

function setup(thread)
  table.insert(threads, thread)
end

function init(args)
  local file = assert(io.open(args[1], "rb"))
  local template = file:read("*a")
  file:close()
  prefix, suffix = template:match("^(.-)@RED@(.*)$")
  assert(prefix, "the scene file has no @RED@")
  red, n = tonumber(args[2]), tonumber(args[3])
  wrk.method = "POST"
  wrk.headers["Content-Type"] = "application/json"
  if args[4] == "parts" then
    parts = {}
    response = function(status, headers, body)
      local timing, sum = headers["Server-Timing"] or "", 0
      for name, ms in timing:gmatch("(%w+);dur=([%d.]+)") do
        if name == "render" or name == "readback" or name == "encode" then sum = sum + tonumber(ms) end
      end
      table.insert(parts, sum)
    end
  end
end

function request()
  n = n + 1
  return wrk.format(nil, nil, nil, prefix .. string.format("%.17g", red + n * 1e-12) .. suffix)
end

function done(summary, latency, requests)
  local all = {}
  for _, thread in ipairs(threads) do
    local own = thread:get("parts")
    if own then for _, ms in ipairs(own) do table.insert(all, ms) end end
  end
  if #all > 0 then
    table.sort(all)
    io.write(string.format("parts_median_ms %.4f\n", all[math.floor((#all + 1) / 2)]))
  end
end
