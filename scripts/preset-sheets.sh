#!/bin/sh
# One sheet of images per preset (docs/presets/<preset>.png): every real volume in the test
# data (../shared/data or $DIAPHANE_TEST_DATA) rendered by diaphane-cli at 256x256 with each
# preset that fits its modality (CT: the three CT presets; MR: brain and body; PET: pet; other
# scalar data: scalar), labelled with the file, the modality the loader gave or inferred and
# the preset; a star marks the preset chosen automatically. Needs ImageMagick's montage.
#
#   scripts/preset-sheets.sh [BUILD_DIR] [OUT_DIR]     (defaults: build, docs/presets)
#   METHOD=shadow scripts/preset-sheets.sh             (default method: phong)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/docs/presets}
data=${DIAPHANE_TEST_DATA:-$root/../shared/data}
method=${METHOD:-phong}
cli=$build/app/diaphane-cli
[ -x "$cli" ] || { echo "preset-sheets: no $cli (build first)" >&2; exit 1; }
[ -d "$data" ] || { echo "preset-sheets: no test data at $data" >&2; exit 1; }
command -v montage >/dev/null || { echo "preset-sheets: montage (ImageMagick) is missing" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

# The real volumes: relative to the data root.
volumes="lidc_idri_0314_ct_subset
totalseg_example/example_ct_sm.nii.gz
totalseg_example/example_ct_dicom_uncompressed_gdcm
dicom2nifti_tests/failing/gantrytilting
stanford_cthead/CThead.nhdr
visible_human_png/ct_png_stack_galmungral
totalseg_example/example_mr_sm.nii.gz
i2nii_format_zoo/nrrd.nhdr
pyradiomics_nrrd/brain1_image.nrrd
pyradiomics_nrrd/brain2_image.nrrd
pyradiomics_nrrd/breast1_image.nrrd
pyradiomics_nrrd/prostate_phantom_subvolume.nrrd
dicom2nifti_tests/generic/compressed_j2k
dicom2nifti_tests/siemens_multiframe/anatomical
seg3d_tooth_and_masks/tooth.nhdr"

echo "$volumes" | while read -r rel; do
    path=$data/$rel
    [ -e "$path" ] || { echo "preset-sheets: skipping $rel (not found)" >&2; continue; }
    # Modality and chosen preset as the loader and the scene builder give them.
    info=$("$cli" info "$path" --json 2>/dev/null) || { echo "preset-sheets: $rel does not load" >&2; continue; }
    set -- $(printf '%s' "$info" | /usr/bin/python3 -c '
import json, sys
j = json.load(sys.stdin)
if "series" in j: j = j["series"][0]
print(j.get("modality", "OT") or "OT", j.get("preset", "scalar"))')
    modality=$1 chosen=$2
    case $modality in
        CT) presets="ct-bone ct-skin ct-lung" ;;
        MR) presets="mr-brain mr-body" ;;
        PT) presets="pet" ;;
        *) presets="scalar" ;;
    esac
    [ "$chosen" = color ] && presets=color
    name=$(echo "$rel" | tr '/' '_')
    for p in $presets; do
        png=$work/$p/$name.png
        mkdir -p "$work/$p"
        if "$cli" render "$path" --preset "$p" --method "$method" --size 256x256 --out "$png" \
            >/dev/null 2>"$work/err"; then
            star=""
            [ "$p" = "$chosen" ] && star=" *"
            printf '%s\n%s, %s%s\n' "$rel" "$modality" "$p" "$star" >"$png.label"
        else
            echo "preset-sheets: $rel with $p failed: $(tail -1 "$work/err")" >&2
            rm -f "$png"
        fi
    done
done

for dir in "$work"/*/; do
    [ -d "$dir" ] || continue
    p=$(basename "$dir")
    set --
    for png in "$dir"*.png; do
        [ -f "$png" ] || continue
        set -- "$@" -label "$(cat "$png.label")" "$png"
    done
    [ $# -gt 0 ] || continue
    montage -font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf "$@" -tile 4x -geometry 256x256+4+4 -pointsize 11 -background '#202020' \
        -fill white "$out/$p.png"
    echo "$out/$p.png: $(( $# / 3 )) volumes"
done
