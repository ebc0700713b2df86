#!/bin/sh
# End-to-end tests of the web page: installs @playwright/test from
# package-lock.json (offline when node_modules is already there) and runs
# every spec in Debian's Chromium against a real `glint serve`.
#   GLINT_BIN        the server binary (default ../../build/server/glint, from tests/web)
#   GLINT_WEB_PORT   its port (default: a free one)
#   GLINT_SCREENSHOTS=1  also rewrite docs/screenshots/*.png
#   extra arguments go to `playwright test` (a spec file, --grep ...)
set -eu
cd "$(dirname "$0")"
if [ ! -x /usr/bin/chromium ] && [ -z "${CHROMIUM:-}" ]; then
  echo "tests/web/run.sh: /usr/bin/chromium is missing: apt-get install -y chromium" >&2
  exit 1
fi
if [ -d node_modules/@playwright/test ]; then
  npm ci --offline --no-audit --no-fund --loglevel=error >/dev/null 2>&1 || npm ci --no-audit --no-fund --loglevel=error
else
  npm ci --no-audit --no-fund --loglevel=error
fi
exec npx --no-install playwright test --reporter=list "$@"
