#!/usr/bin/env bash
# Builds the .deb with cpack from the build tree BUILD_DIR, unpacks it with dpkg -x into a
# temporary root and checks it from there: the files are where Debian looks for them, the
# dependencies are declared, diaphane-cli runs (--version, a small render to PNG), and the
# desktop entry, the AppStream metainfo, the MIME package and the man pages validate.
# usage: package_test.sh BUILD_DIR VERSION EXPECT_GUI(0|1)
set -euo pipefail
build=$1 version=$2 expect_gui=$3

fail() { echo "FAIL: $*" >&2; exit 1; }
for tool in cpack dpkg dpkg-deb dpkg-shlibdeps desktop-file-validate appstreamcli \
            update-mime-database man; do
    command -v "$tool" >/dev/null || fail "$tool is missing (bash scripts/setup.sh installs it)"
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# 1. The package, into a folder of its own (the build tree's own .deb, if any, stays).
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/out" >"$tmp/cpack.log" 2>&1 ||
    { cat "$tmp/cpack.log"; fail "cpack failed"; }
debs=("$tmp"/out/diaphane_"$version"_*.deb)
[ -f "${debs[0]}" ] || { cat "$tmp/cpack.log"; fail "no diaphane_${version}_*.deb"; }
deb=${debs[0]}
echo "package: $(basename "$deb") ($(stat -c %s "$deb") bytes)"

# 2. Its control data: name, version, and dependencies from dpkg-shlibdeps plus the explicit.
info=$(dpkg-deb -I "$deb")
grep -q "^ Package: diaphane$" <<<"$info" || fail "not package diaphane: $info"
grep -q "^ Version: $version$" <<<"$info" || fail "version is not $version: $info"
depends=$(dpkg-deb -f "$deb" Depends)
echo "depends: $depends"
for dep in libc6 libstdc++6 libpng16-16 libgl1-mesa-dri; do
    grep -q "\b$dep\b" <<<"$depends" || fail "Depends lacks $dep"
done
if [ "$expect_gui" = 1 ]; then
    grep -q "libqt6widgets6" <<<"$depends" || fail "Depends lacks libqt6widgets6"
fi

# 3. Unpacked: every file where Debian's tools look for it.
root=$tmp/root
dpkg -x "$deb" "$root"
id=org.diaphane.Diaphane
expected=(
    usr/bin/diaphane-cli
    usr/share/man/man1/diaphane-cli.1.gz
    usr/share/applications/$id.desktop
    usr/share/metainfo/$id.metainfo.xml
    usr/share/mime/packages/$id.xml
    usr/share/icons/hicolor/scalable/apps/$id.svg
    usr/share/doc/diaphane/copyright
    usr/share/doc/diaphane/changelog.gz
)
for size in 16 22 24 32 48 64 128 256; do
    expected+=("usr/share/icons/hicolor/${size}x${size}/apps/$id.png")
done
if [ "$expect_gui" = 1 ]; then
    expected+=(usr/bin/diaphane usr/share/man/man1/diaphane.1.gz)
fi
for f in "${expected[@]}"; do
    [ -f "$root/$f" ] || fail "the package lacks /$f"
done
for size in 16 256; do
    file "$root/usr/share/icons/hicolor/${size}x${size}/apps/$id.png" |
        grep -q "PNG image data, $size x $size" || fail "the ${size}px icon is not a ${size}x$size PNG"
done

# 4. The CLI from the unpacked root.
cli=$root/usr/bin/diaphane-cli
[ "$("$cli" --version)" = "diaphane-cli $version" ] || fail "--version: $("$cli" --version)"
png=$tmp/head.png
"$cli" render --phantom head --size 32x32 --resolution 32 --out "$png" >"$tmp/render.log" 2>&1 ||
    { cat "$tmp/render.log"; fail "render failed"; }
file "$png" | grep -q "PNG image data, 32 x 32" || fail "render wrote no 32x32 PNG: $(file "$png")"
# Not one flat colour: the phantom is in the picture (an all-equal image compresses to < 100 B).
[ "$(stat -c %s "$png")" -gt 200 ] || fail "the rendered PNG looks blank"
echo "render: $(file -b "$png")"
# The example projects, rendered from where the package puts them (their data is a phantom),
# once the CLI reads projects.
for example in "$root"/usr/share/diaphane/examples/*.diaphane; do
    [ -f "$example" ] && "$cli" --help | grep -q -- "--project" || continue
    "$cli" render --project "$example" --size 32x32 --out "$tmp/example.png" \
        >"$tmp/example.log" 2>&1 || { cat "$tmp/example.log"; fail "render --project $example"; }
    file "$tmp/example.png" | grep -q "PNG image data, 32 x 32" || fail "$example: no 32x32 PNG"
    echo "example: $(basename "$example") renders"
done

# 5. Desktop integration validates.
desktop-file-validate "$root/usr/share/applications/$id.desktop" ||
    fail "desktop-file-validate"
# validate-tree: the metainfo, and that its launchable .desktop file is in the same root.
appstreamcli validate-tree --no-net "$root" || fail "appstreamcli validate-tree"
grep -q "<release version=\"$version\"" "$root/usr/share/metainfo/$id.metainfo.xml" ||
    fail "the metainfo has no <release> for $version"
mkdir -p "$tmp/mime/packages"
cp "$root/usr/share/mime/packages/$id.xml" "$tmp/mime/packages/"
update-mime-database "$tmp/mime" 2>"$tmp/mime.log" || { cat "$tmp/mime.log"; fail "MIME package"; }
grep -q "application/x-diaphane-project:\*\.diaphane" "$tmp/mime/globs2" ||
    fail "the MIME package does not map *.diaphane"

# 6. The man pages format without warnings (lintian's check), and the CLI's page names every
#    command and option that its --help lists.
cli_page=$(zcat "$root/usr/share/man/man1/diaphane-cli.1.gz" | sed 's/\\-/-/g')
words=$("$cli" --help | grep -oE '(^  [a-z]+ |--[a-z][a-z-]*)' | sort -u)
[ "$(wc -w <<<"$words")" -gt 20 ] || fail "diaphane-cli --help lists too few options: $words"
for word in $words; do
    grep -qF -- "$word" <<<"$cli_page" || fail "man diaphane-cli does not mention $word"
done
for page in "$root"/usr/share/man/man1/*.1.gz; do
    warnings=$(LC_ALL=C.UTF-8 MANROFFSEQ='' MANWIDTH=80 \
               man --warnings -E UTF-8 -l -Tutf8 -Z "$page" 2>&1 >/dev/null)
    [ -z "$warnings" ] || fail "$(basename "$page"): $warnings"
done
echo "packaging_deb: every check passed"
