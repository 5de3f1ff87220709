# A phase-diagram sweep over the mass, each map run in 4 shards (a cluster's array job) and
# merged; then read and summarised with the standard library only. The sweep, in a shell:
#   for m in 0.1 0.15 0.2; do
#     for k in 1 2 3 4; do rototaxis phase-diagram --m $m --nx 64 --ny 64 --shard $k/4 > m$m-$k.json; done
#     rototaxis merge m$m-*.json > m$m.json   # exit 2, one line, if a shard is missing or foreign
#   done
import json
import sys
from pathlib import Path

runs = []
for path in Path(sys.argv[1] if len(sys.argv) > 1 else ".").glob("m*.json"):
    if "-" not in path.stem:  # a merged run, not one of its shards
        runs.append(json.loads(path.read_text()))
for run in sorted(runs, key=lambda r: r["params"]["m"]):
    nx, codes = run["nx"], run["codes"]  # row-major from the smallest R_int: 0 confined, 1 escaped
    rows = [codes[i : i + nx] for i in range(0, len(codes), nx)]
    top = max((j + 1 for j, row in enumerate(rows) if 0 in row), default=0)
    print(f"m = {run['params']['m']}: confined {run['confined_fraction']:.4f}, failed {run['failed']}, "
          f"confined starts in the lowest {top} of {len(rows)} rows of R_int (engine {run['engine']})")
# To plot it (numpy and matplotlib; not run by the tests):
#   import numpy as np, matplotlib.pyplot as plt
#   m = np.array([r["params"]["m"] for r in runs]); f = np.array([r["confined_fraction"] for r in runs])
#   plt.plot(m[m.argsort()], f[m.argsort()], "o-"); plt.xlabel("m"); plt.ylabel("confined fraction"); plt.show()
