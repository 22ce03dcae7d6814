#!/usr/bin/env bash
# Builds the Debian packages with CPack and checks the program's one as a user would get it:
#   bash scripts/package.sh [OUTDIR]
# Makes OUTDIR/hexaglide_<version>_<arch>.deb (the program, its assets, hexaglide(1)) and
# OUTDIR/hexaglide-dev_<version>_<arch>.deb (the core library for controllers); OUTDIR defaults
# to build/package/dist; and OUTDIR/python3-hexaglide_<version>_<arch>.deb (the Python module).
# Then it shows the package's fields, unpacks it with dpkg-deb -x into a
# temporary folder and runs the program from there (outside the source tree): --version, the
# thesis' Fig. 5.2, a picture, the sample trajectory it finds beside itself, its manual page.
# Install it with:  apt install ./build/package/dist/hexaglide_*.deb
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/build/package/dist}"
bash "$root/scripts/setup.sh" package
build="$root/build/package"
bash "$root/scripts/build.sh" "$build" -DCMAKE_BUILD_TYPE=Release -DHEXAGLIDE_BUILD_TESTS=OFF \
  -DHEXAGLIDE_BUILD_BENCHMARKS=OFF -DCMAKE_INSTALL_PREFIX=/usr
mkdir -p "$out"
(cd "$build" && cpack -G DEB -B "$out/cpack" >"$build/cpack.log" 2>&1) || { cat "$build/cpack.log" >&2; exit 1; }
mv "$out"/cpack/*.deb "$out"/
rm -rf "$out/cpack"
deb="$(ls "$out"/hexaglide_*.deb)"
echo "== $deb ==" >&2
dpkg-deb --field "$deb" Package Version Architecture Depends Recommends Installed-Size >&2

scratch="$(mktemp -d /tmp/hexaglide_deb_XXXXXX)"
trap 'rm -rf "$scratch"' EXIT
dpkg-deb -x "$deb" "$scratch/root"
program="$scratch/root/usr/bin/hexaglide"
mkdir "$scratch/run"
cd "$scratch/run"
fail() { echo "package.sh: $*" >&2; exit 1; }
[ "$("$program" --version)" = "hexaglide $(dpkg-deb --field "$deb" Version)" ] || fail "--version is wrong"
fig="$("$program" jacobian --pose 200,100,400,pi/6,0,0)"
grep -qF -- '   -0.1107    0.9838   -1.0000   90.5164  248.3758  234.3241' <<<"$fig" || fail "no Fig. 5.2: $fig"
grep -qF -- 'det(Phi_q) = -3.59609e+07' <<<"$fig" || fail "no det(Phi_q) of Fig. 5.2: $fig"
sample="$scratch/root/usr/share/hexaglide/assets/trajectories/circle.csv"
menu="$(printf '8\n\n0\n' | "$program" --no-images -o menu 2>&1)" || fail "option 8 with its default failed: $menu"
grep -qF "Enter the trajectory file [$sample]" <<<"$menu" || fail "option 8 does not default to $sample: $menu"
"$program" ik --trajectory "$sample" >/dev/null || fail "ik of the shipped sample failed"
"$program" draw --width 64 --height 48 -o pictures >/dev/null || fail "draw failed (libOSMesa is loaded at the first picture)"
[ -s pictures/draw_3d.png ] || fail "draw wrote no draw_3d.png"
man="$(gzip -dc "$scratch/root/usr/share/man/man1/hexaglide.1.gz")"
grep -q '^\.TH HEXAGLIDE 1' <<<"$man" || fail "no manual page"
# The page names the installed sample, not the build tree's (troff writes '-' as '\-').
grep -qF 'default the sample /usr/share/hexaglide/assets/trajectories/circle.csv' <<<"$man" ||
  fail "the manual page does not name the installed sample"
! grep -qF -e "$build" -e "${build//-/\\-}" -e "$root" -e "${root//-/\\-}" <<<"$man" ||
  fail "the manual page names the build or source tree"
[ -f "$scratch/root/usr/share/doc/hexaglide/copyright" ] || fail "no copyright file"
echo "package.sh: $deb unpacked in a temporary folder and run from there: Fig. 5.2, a picture, the sample trajectory and the manual page are right" >&2

python_deb="$(ls "$out"/python3-hexaglide_*.deb)"
echo "== $python_deb ==" >&2
dpkg-deb --field "$python_deb" Package Version Architecture Depends Installed-Size >&2
dpkg-deb -x "$python_deb" "$scratch/python"
module_dir="$scratch/python/usr/lib/python3/dist-packages"
jac="$(PYTHONPATH="$module_dir" PYTHONNOUSERSITE=1 /usr/bin/python3 -c "import hexaglide, math
print(hexaglide.__file__)
print(' '.join(f'{v:.4f}' for v in hexaglide.jacobian(hexaglide.Robot(), [200, 100, 400, math.pi / 6, 0, 0]).jac[0]))")" ||
  fail "the Python module does not import from the package"
grep -qF -- "$module_dir/hexaglide." <<<"$jac" || fail "hexaglide imported from elsewhere: $jac"
grep -qF -- "-0.1107 0.9838 -1.0000 90.5164 248.3758 234.3241" <<<"$jac" || fail "no Fig. 5.2 through Python: $jac"
[ -f "$scratch/python/usr/share/doc/python3-hexaglide/copyright" ] || fail "no copyright file in python3-hexaglide"
echo "package.sh: $python_deb unpacked and imported from there: Fig. 5.2 through Python is right" >&2
ls "$out"/*.deb
