#!/usr/bin/env bash
# Package.DebHoldsEverythingAndEvaluates (docs/INSTALL.md, "The Debian package"): cpack -G DEB
# of the build folder BUILD into WORK, then the package's name, control fields and file list,
# and, unpacked into a fresh root with dpkg -x, the installed CLI's `evaluate` of the installed
# paper problem and the installed Python module, compared with README's figures of the
# paper's design (A_w = 0.0390469 m rad) and with the build's own CLI.
# Usage: deb.sh BUILD WORK VERSION
set -euo pipefail
build=$1 work=$2 version=$3
fail() { echo "FAILED: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"
(cd "$build" && cpack -G DEB -B "$work" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log" >&2; fail "cpack -G DEB"; }
arch=$(dpkg --print-architecture)
deb="$work/springopt_${version}_${arch}.deb"
[[ -f $deb ]] || fail "no $deb (found: $(ls "$work"/*.deb 2>/dev/null))"

# Control fields.
[[ $(dpkg-deb -f "$deb" Package) == springopt ]] || fail "Package: $(dpkg-deb -f "$deb" Package)"
[[ $(dpkg-deb -f "$deb" Version) == "$version" ]] || fail "Version: $(dpkg-deb -f "$deb" Version)"
[[ $(dpkg-deb -f "$deb" Architecture) == "$arch" ]] || fail "Architecture: $(dpkg-deb -f "$deb" Architecture)"
depends=$(dpkg-deb -f "$deb" Depends)
# The shared libraries the binaries link, as dpkg-shlibdeps names their packages.
for lib in libgsl libnlopt libc6 libstdc++6 python3; do
  [[ $depends == *"$lib"* ]] || fail "Depends lacks $lib: $depends"
done

# The file list.
files=$(dpkg-deb -c "$deb" | awk '{print $6}')
need=(./usr/bin/springopt ./usr/include/springopt/spring.hpp ./usr/include/springopt/version.hpp
      ./usr/share/springopt/problems/zhang2020.json ./usr/share/springopt/catalogs/zhang2020-series.json
      ./usr/share/man/man1/springopt.1.gz)
for f in "${need[@]}"; do grep -qx -- "$f" <<< "$files" || fail "the package lacks $f"; done
for pat in '/libspringopt\.a$' '/libspringopt_report\.a$' '/cmake/springopt/springoptConfig\.cmake$' '/pkgconfig/springopt\.pc$' \
           '^\./usr/lib/python3/dist-packages/springopt\.cpython-[^/]*\.so$' '^\./usr/lib/python3/dist-packages/springopt\.pyi$'; do
  grep -Eq -- "$pat" <<< "$files" || fail "the package has no file matching $pat"
done

# Unpacked into a fresh root: the installed CLI on the installed paper problem.
root="$work/root"
dpkg -x "$deb" "$root"
zcat "$root/usr/share/man/man1/springopt.1.gz" | grep -q '^\.TH SPRINGOPT "1"' || fail "springopt.1 is not a man page"
zcat "$root/usr/share/man/man1/springopt.1.gz" | grep -q '—' || fail "springopt.1 lost the --help text's UTF-8 (help2man needs --locale=C.UTF-8)"
design=n=10,material=4,R=0.015,r=0.0015
"$root/usr/bin/springopt" evaluate "$root/usr/share/springopt/problems/zhang2020.json" --design $design > "$work/installed.json"
"$build/springopt" evaluate "$build/../problems/zhang2020.json" --design $design > "$work/built.json" 2>/dev/null ||
  "$build/springopt" evaluate "$(dirname "$0")/../../problems/zhang2020.json" --design $design > "$work/built.json"
/usr/bin/python3 - "$work/installed.json" "$work/built.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert f"{a['A_w']:.7f}" == "0.0390469", "installed CLI: A_w = %r, README gives 0.0390469" % a["A_w"]
assert a["A_w"] == b["A_w"] and a["min_fJ"] == b["min_fJ"], "installed and built CLI differ: %r %r" % (a["A_w"], b["A_w"])
PY
# The installed Python module (README's lines) from the unpacked dist-packages.
(cd "$root/usr/share/springopt" && PYTHONPATH="$root/usr/lib/python3/dist-packages" PYTHONNOUSERSITE=1 /usr/bin/python3 -c '
import springopt, sys
assert springopt.__file__.startswith(sys.argv[1]), springopt.__file__
p = springopt.load_problem("problems/zhang2020.json")
e = springopt.evaluate(p, springopt.Design(n=10, material=4, R=0.015, r=0.0015))
assert f"{e.A_w:.7f}" == "0.0390469", e.A_w
' "$root") || fail "the installed Python module"
echo "ok: $deb ($(du -k "$deb" | cut -f1) kB), Depends: $depends"
