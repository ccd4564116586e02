#!/usr/bin/env bash
# Tandem's Campbell sweep against the same sweep in numpy/scipy, in one run; then the N-mode
# synthesis's sweep (N = 1 and 3) against numpy on Tandem's own matrices.
#   bash benches/compare.sh
# Installs numpy and scipy into target/bench-venv (once) from PyPI.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=target/bench-venv
if ! "$venv/bin/python" -c "import numpy, scipy" 2>/dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet numpy scipy
fi
"$venv/bin/python" -c "import numpy, scipy; print('numpy', numpy.__version__, 'scipy', scipy.__version__)"
echo "== Tandem (cargo bench --bench solve campbell_400)"
cargo bench --locked --bench solve -- campbell_400 2>&1 | grep -E "campbell_400|fastest"
echo "== numpy/scipy (benches/campbell_numpy.py)"
# Unset the OpenBLAS overrides some machines here carry, for numpy's fastest kernels.
env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE "$venv/bin/python" benches/campbell_numpy.py
echo "== Tandem, N-mode synthesis (cargo bench --bench solve synthesis_sweep_400)"
cargo bench --locked --bench solve -- synthesis_sweep_400 2>&1 | grep -E "synthesis_sweep_400|^ *[├╰]"
for n in 1 3; do
  matrices="target/synthesis-$n.json"
  cargo run --locked --release --quiet -- matrix --config assets/examples/tn3849-structure.toml \
    --bending-modes "$n" > "$matrices"
  env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE "$venv/bin/python" benches/synthesis_numpy.py "$matrices"
done
