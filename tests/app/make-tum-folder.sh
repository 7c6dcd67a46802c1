#!/bin/sh
# make-tum-folder.sh SRC DEST: builds a TUM RGB-D folder from SRC/color/*.png and
# SRC/depth/*.png (images named <timestamp>.png, as in ../shared/data/tum/fr1-360-5frames),
# writing rgb.txt and depth.txt from the file names. Exits 77 (ctest: skipped) when SRC
# is absent.
set -eu
src=$1
dest=$2
if [ ! -d "$src/color" ] || [ ! -d "$src/depth" ]; then
  echo "SKIP: TUM images $src/color and $src/depth are absent; this test needs ../shared/data/tum"
  exit 77
fi
rm -rf "$dest"
mkdir -p "$dest/rgb" "$dest/depth"
cp "$src"/color/*.png "$dest/rgb/"
cp "$src"/depth/*.png "$dest/depth/"
for kind in rgb depth; do
  {
    echo "# $kind images of TUM RGB-D fr1/360, listed from their file names"
    echo "# timestamp filename"
    for file in "$dest/$kind"/*.png; do
      name=$(basename "$file")
      echo "${name%.png} $kind/$name"
    done
  } > "$dest/$kind.txt"
done
echo "built $dest from $src"
