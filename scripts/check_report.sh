#!/usr/bin/env bash
# Opens an hmloco report in a real headless browser (Debian's chromium) and fails unless every
# image decoded and every table is there: the report's inline script writes its own check into
# <body data-report-check="ok images=N/N tables=M/M">, read back from chromium's --dump-dom.
# Also writes a screenshot beside the report. Usage: scripts/check_report.sh REPORT.html
# (installs chromium with apt-get when it is missing).
set -euo pipefail
report=$(realpath "$1")
browser=$(command -v chromium || command -v chromium-browser || true)
if [[ -z "$browser" ]]; then
  SUDO=$([[ $(id -u) -eq 0 ]] && echo "" || echo sudo)
  $SUDO apt-get install -y --no-install-recommends chromium >/dev/null
  browser=$(command -v chromium)
fi
flags=(--headless --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=10000)
dom=$("$browser" "${flags[@]}" --dump-dom "file://$report" 2>/dev/null)
check=$(grep -o 'data-report-check="[^"]*"' <<<"$dom" | head -1 | cut -d'"' -f2)
"$browser" "${flags[@]}" --window-size=1600,2400 --screenshot="${report%.html}.screenshot.png" \
  "file://$report" >/dev/null 2>&1 || true
echo "${report}: ${check:-no check ran: the inline script of the page did not run}"
[[ "$check" == ok* ]]
