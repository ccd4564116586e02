#!/usr/bin/env bash
# Makes assets/fonts/Ubuntu-Light-subset.ttf, the app's one typeface: egui's Ubuntu-Light cut to
# what Tandem prints and a user may type (Latin with its Latin-1 and Extended-A letters, combining
# marks such as the macron of b̄0, Greek, phonetic super- and subscripts, punctuation, super- and
# subscripts, letter-like symbols, arrows, mathematical operators, technical symbols, box drawing
# and geometric shapes — egui's fallback glyph ◻ among them). Hinting is dropped: egui rasterizes
# without it. Run once when the set changes; the result is committed (it is not built).
#   pip install fonttools && bash scripts/subset-font.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source=$(ls ~/.cargo/registry/src/*/epaint_default_fonts-0.37.0/fonts/Ubuntu-Light.ttf | head -1)
pyftsubset "$source" \
  --unicodes="U+0020-007E,U+00A0-017F,U+0300-036F,U+0370-03FF,U+1D00-1DBF,U+2000-20CF,U+2100-214F,U+2190-21FF,U+2200-22FF,U+2300-23FF,U+2500-25FF,U+2C60-2C7F" \
  --layout-features='*' --no-hinting --output-file=assets/fonts/Ubuntu-Light-subset.ttf
# The Ubuntu Font Licence (clause 2c): a modified version that is not substantially changed keeps
# the name and appends "derivative X".
python3 - <<'PY'
from fontTools.ttLib import TTFont
path = "assets/fonts/Ubuntu-Light-subset.ttf"
font = TTFont(path)
for record in font["name"].names:
    if record.nameID in (1, 3, 4, 6, 16):
        text = record.toUnicode()
        suffix = "-derivative-Tandem" if record.nameID == 6 else " derivative Tandem"
        if "derivative" not in text:
            record.string = text + suffix
font.save(path)
PY
cp "$(dirname "$source")/UFL.txt" assets/fonts/UFL.txt
ls -l assets/fonts
