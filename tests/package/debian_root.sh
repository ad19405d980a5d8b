#!/usr/bin/env bash
# A clean Debian 12 root as a tarball, `mmdebstrap --variant=minbase bookworm` from Debian's
# mirror (the same suites as the machine's apt: bookworm, -updates, -security), for the package
# and container tests. Kept between runs in the build folder; made again when older than a week,
# so that a long-lived build folder does not test against stale security updates.
#   debian_root.sh TARBALL
set -euo pipefail
[[ $# -eq 1 ]] || { echo "usage: $0 TARBALL" >&2; exit 2; }
tarball=$1
if ((EUID != 0)); then
  echo "SKIP: mmdebstrap needs root here (it makes device nodes and runs apt in a chroot)"
  exit 77
fi
command -v mmdebstrap >/dev/null || { echo "FAIL: mmdebstrap is missing (tools/setup.sh installs it)" >&2; exit 1; }
if [[ -f $tarball ]] && [[ -z $(find "$tarball" -mtime +7) ]]; then
  echo "debian_root: $tarball is less than a week old: kept"
  exit 0
fi
mirror=${UAVCOV_DEBIAN_MIRROR:-http://deb.debian.org/debian}
security=${UAVCOV_DEBIAN_SECURITY:-http://deb.debian.org/debian-security}
mkdir -p "$(dirname "$tarball")"
partial=$tarball.partial
trap 'rm -f "$partial"' EXIT
start=$(date +%s)
# stdin from /dev/null: mmdebstrap reads sources from a non-terminal stdin otherwise.
timeout 840 mmdebstrap --variant=minbase --format=tar bookworm "$partial" \
  "deb $mirror bookworm main" "deb $mirror bookworm-updates main" \
  "deb $security bookworm-security main" </dev/null
mv "$partial" "$tarball"
echo "debian_root: $tarball made in $(($(date +%s) - start)) s ($(du -m "$tarball" | cut -f1) MB)"
