#!/usr/bin/env bash
# The Debian package in a clean Debian 12 root: installed there with apt from the package file
# alone (its Depends come from Debian's mirror), then, with the installed files only, figure 9
# flown by `uavcov run` of the installed scenario inside the root and a network namespace with
# only loopback up. Its visits.csv must equal the build tree's `uavcov sim` of the same scenario
# and seed, byte for byte; the installed `uavcov report` and `uavcov figure` must draw.
#   package_test.sh BUILD_DIR VERSION ROOT_TARBALL PROJECT_SOURCE_DIR
set -uo pipefail
[[ $# -eq 4 ]] || { echo "usage: $0 BUILD_DIR VERSION ROOT_TARBALL PROJECT_SOURCE_DIR" >&2; exit 2; }
build=$(readlink -f "$1")
version=$2
tarball=$3
src=$(readlink -f "$4")
if ((EUID != 0)); then
  echo "SKIP: needs root (a chroot, and mount, PID and network namespaces)"
  exit 77
fi
seed=3
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

debs=("$build"/uavcov_"$version"_*.deb)
[[ ${#debs[@]} -eq 1 && -f ${debs[0]} ]] || { echo "FAIL: no single $build/uavcov_${version}_*.deb (the package_deb test makes it)" >&2; exit 1; }
deb=${debs[0]}
[[ -f $tarball ]] || { echo "FAIL: no root tarball $tarball (the debian_root test makes it)" >&2; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-package.XXXXXX")
root=$work/root
# Every mount below is made inside a private mount namespace that dies with its command, so
# removing the folder is all the cleaning there is.
trap 'rm -rf "$work"' EXIT
mkdir "$root"
tar -C "$root" -xf "$tarball" || { echo "FAIL: cannot unpack $tarball" >&2; exit 1; }

# in_root [--isolated] [--archives DIR] SECONDS CMD...: CMD in the root, in its own mount and PID
# namespaces (/proc, /dev, a private /dev/shm; every process of it killed when it ends), at most
# SECONDS. --isolated adds a network namespace with only loopback up, as tools/isolated;
# --archives DIR is apt's package cache (so a second install downloads nothing).
in_root() {
  local net=() isolated=no archives=
  [[ $1 == --isolated ]] && { net=(--net); isolated=yes; shift; }
  [[ $1 == --archives ]] && { archives=$2; shift 2; }
  local seconds=$1; shift
  timeout -k 10 "$seconds" unshare --mount --propagation private --pid --fork --kill-child "${net[@]}" -- \
    sh -c 'root=$1 isolated=$2 archives=$3; shift 3
      mount -t proc proc "$root/proc" && mount --rbind /dev "$root/dev" &&
      mount -t tmpfs -o mode=1777 tmpfs "$root/dev/shm" &&
      { [ -z "$archives" ] || mount --bind "$archives" "$root/var/cache/apt/archives"; } &&
      { [ "$isolated" = no ] || ip link set lo up; } &&
      exec chroot "$root" env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 \
        DEBIAN_FRONTEND=noninteractive "$@"' in-root "$root" "$isolated" "$archives" "$@"
}

# ---- install ---------------------------------------------------------------------------------
# The downloaded Depends are kept beside the root tarball for the next install (the container
# image's build uses them too). dpkg's unsafe I/O skips its fsyncs, minutes on a busy disk, for
# a root that is thrown away anyway.
archives=$(dirname "$tarball")/apt-archives
mkdir -p "$archives/partial"
cp /etc/resolv.conf "$root/etc/resolv.conf"
cp "$deb" "$root/tmp/"
start=$(date +%s)
if ! in_root --archives "$archives" 600 sh -c "apt-get update -qq && apt-get install -y -qq --no-install-recommends -o Dpkg::Options::=--force-unsafe-io /tmp/$(basename "$deb") >/tmp/apt.log 2>&1 && apt-get autoclean -qq || { tail -n 30 /tmp/apt.log; exit 1; }"; then
  echo "FAIL: apt-get install of $(basename "$deb") into a clean Debian 12 root" >&2
  exit 1
fi
echo "RESULT installed in $(($(date +%s) - start)) s: a root of $(du -sm "$root" | cut -f1) MB, $(du -sm "$archives" | cut -f1) MB of packages downloaded or cached"
rm "$root/etc/resolv.conf"

depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for p in libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libboost-program-options1.74.0 libgdal32 \
         python3-matplotlib python3-munkres fastdds-tools openssl; do
  grep -qE "(^|, )$p( |,|$)" <<<"$depends" || fail "Depends lacks $p"
done
# python3-munkres in Depends keeps apt from choosing python3-scipy, and through it a compiler.
[[ ! -e $root/usr/bin/gcc-12 ]] || fail "installing the package brought gcc (python3-scipy chosen for python3-fonttools?)"
for f in usr/bin/uavcov usr/bin/uavcov-world usr/bin/uavcov-uav usr/bin/uavcov-monitor \
         usr/share/uavcov/plot/uavcov_plot.py usr/share/uavcov/idl/uavcov.idl \
         usr/share/uavcov/scenarios/dem/valley.asc usr/share/doc/uavcov/README.md \
         usr/share/man/man1/uavcov.1.gz usr/share/man/man1/uavcov-world.1.gz \
         usr/share/man/man1/uavcov-uav.1.gz usr/share/man/man1/uavcov-monitor.1.gz; do
  [[ -f $root/$f ]] || fail "the package does not install /$f"
done
for f in "$src"/scenarios/*.yaml; do
  cmp -s "$f" "$root/usr/share/uavcov/scenarios/$(basename "$f")" ||
    fail "/usr/share/uavcov/scenarios/$(basename "$f") is not the shipped $(basename "$f")"
done
# What the build tree holds is out of reach in the root anyway; a path into it compiled into an
# executable would still be a bug (it would point at nothing on a user's machine).
for f in "$root"/usr/bin/uavcov*; do
  ! grep -qa "$src" "$f" || fail "$(basename "$f") has the source path $src compiled in"
done

# ---- fly figure 9 with the installed files, against the build tree's sim ----------------------
run=/tmp/fig9-run
start=$(date +%s)
if ! in_root --isolated 300 uavcov run /usr/share/uavcov/scenarios/fig9.yaml --seed $seed \
       --out $run --timeout 240 -q >"$work/run.log" 2>&1; then
  fail "the installed uavcov run of fig9 failed"; tail -n 30 "$work/run.log" >&2
fi
echo "RESULT installed uavcov run fig9 seed $seed in $(($(date +%s) - start)) s"
"$build/bin/uavcov" sim "$src/scenarios/fig9.yaml" --seed $seed --out "$work/sim" -q >/dev/null ||
  fail "the build tree's uavcov sim of fig9 failed"
if [[ -s $root$run/visits.csv && -s $work/sim/visits.csv ]]; then
  if cmp -s "$root$run/visits.csv" "$work/sim/visits.csv"; then
    echo "RESULT visits.csv identical: $(($(wc -l <"$work/sim/visits.csv") - 1)) visits"
  else
    fail "visits.csv of the installed run differs from the build tree's sim: $(diff "$root$run/visits.csv" "$work/sim/visits.csv" | head -3)"
  fi
else
  fail "visits.csv missing (installed run: $root$run, sim: $work/sim)"
fi

# ---- the installed plotting: the script and the scenarios found from /usr/bin ----------------
in_root 120 uavcov report $run >"$work/report.log" 2>&1 || { fail "installed uavcov report failed"; tail "$work/report.log" >&2; }
[[ -s $root$run/snapshots.png ]] || fail "installed uavcov report drew no snapshots.png"
in_root 180 uavcov figure 9 --seeds 2 --duration 100 --out /tmp/fig9 -q >"$work/figure.log" 2>&1 ||
  { fail "installed uavcov figure 9 failed"; tail "$work/figure.log" >&2; }
[[ -s $root/tmp/fig9/figure9.png ]] || fail "installed uavcov figure 9 drew no figure9.png"

# ---- and it goes away cleanly ----------------------------------------------------------------
in_root 120 dpkg --purge uavcov >"$work/purge.log" 2>&1 || fail "dpkg --purge uavcov failed"
[[ ! -e $root/usr/share/uavcov && ! -e $root/usr/bin/uavcov ]] || fail "dpkg --purge left files behind"

((failures == 0)) && echo "package: $(basename "$deb") installs, flies and draws from its own files"
exit $((failures > 0))
