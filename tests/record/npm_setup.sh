#!/usr/bin/env bash
# Installs the npm packages the record tests read recordings and the live view with (the field's
# own readers: @mcap/core, @foxglove/omgidl-*, @foxglove/ws-protocol), at the versions pinned in
# package-lock.json beside this script, from the npm registry into DEST/node_modules (the build
# tree: node_modules is never committed). Does nothing when DEST already has exactly these.
#   npm_setup.sh DEST
set -euo pipefail
[[ $# -eq 1 ]] || { echo "usage: $0 DEST" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
dest=$1
command -v npm >/dev/null || { echo "npm_setup: npm is not installed (tools/setup.sh installs it)" >&2; exit 1; }
mkdir -p "$dest"
if [[ -d $dest/node_modules ]] && cmp -s "$here/package-lock.json" "$dest/package-lock.json"; then
  echo "npm_setup: packages in $dest are those of package-lock.json"
  exit 0
fi
cp "$here/package.json" "$here/package-lock.json" "$dest/"
rm -rf "$dest/node_modules"
# Bounded: a registry that does not answer fails the set-up instead of hanging the suite.
timeout 300 npm ci --prefix "$dest" --no-audit --no-fund --loglevel=error
echo "npm_setup: installed $(ls "$dest/node_modules" "$dest/node_modules/@foxglove" "$dest/node_modules/@mcap" | grep -vc ':$') packages into $dest"
