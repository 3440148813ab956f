#!/usr/bin/env bash
# The browser the review page's tests drive (tests/review/test_browser.py): Debian's Chromium and its
# driver at /usr/bin, so Selenium uses them and selenium-manager downloads nothing. A no-op when both
# are there already; otherwise installs the two packages with apt-get (as root, or through sudo).
set -euo pipefail
if [[ -x /usr/bin/chromium && -x /usr/bin/chromedriver ]]; then
    exit 0
fi
if ! command -v apt-get >/dev/null 2>&1; then
    echo "error: scripts/install_browser.sh: no apt-get here (fix: install Chromium and chromedriver so that /usr/bin/chromium and /usr/bin/chromedriver exist)" >&2
    exit 1
fi
sudo=()
if [[ $(id -u) -ne 0 ]]; then
    sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends chromium chromium-driver >/dev/null
/usr/bin/chromium --version 2>/dev/null >&2 || true  # its launcher script complains on stderr; the version is on stdout
