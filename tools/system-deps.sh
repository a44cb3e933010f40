#!/usr/bin/env bash
# Make sure the programs that are not Python or npm packages are present.
#
#   tools/system-deps.sh book   make, Node.js and npm (MathJax is installed with `npm ci`)
#   tools/system-deps.sh test   the same, plus Debian's Chromium for the browser check
#
# What is missing is installed with apt-get when running as root (Debian); otherwise one
# line says what to install and the script exits 1. Used by the Makefile and .ci/run alike.
set -euo pipefail

what=${1:-test}
case "$what" in
  book | test) ;;
  *) echo "system-deps.sh: unknown target '$what' (use book or test)" >&2; exit 2 ;;
esac

chromium=${CHROMIUM:-/usr/bin/chromium}
missing=()  # Debian package names
command -v make >/dev/null 2>&1 || missing+=(make)
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)
if [ "$what" = test ] && [ ! -x "$chromium" ]; then missing+=(chromium); fi
[ "${#missing[@]}" -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ] || ! command -v apt-get >/dev/null 2>&1; then
  echo "missing ${missing[*]}: install with 'sudo apt-get install -y ${missing[*]}' (Debian) and run make again" >&2
  exit 1
fi
echo "installing ${missing[*]} with apt-get"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq "${missing[@]}" >/dev/null
