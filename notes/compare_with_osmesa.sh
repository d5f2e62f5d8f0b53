#!/bin/bash
# usage: cmp.sh script [env...]; compares glemu vs Mesa at SIZE
cd /tmp/tx
env "${@:2}" SIZE=${SIZE:-160} OUT=/tmp/tx/m.npy python3 /tmp/m/osm.py $1 >/dev/null 2>&1 || echo MESAFAIL
env "${@:2}" SIZE=${SIZE:-160} OUT=/tmp/tx/g.npy python3 run_glemu.py $1 2>&1 | grep -v "compiling its kernels" | tail -3
python3 -c "
import numpy as np
m=np.load('/tmp/tx/m.npy').astype(int); g=np.load('/tmp/tx/g.npy').astype(int)
d=np.abs(m-g).max(axis=2); print('${*:2}', 'max', d.max(), 'count', (d>0).sum())"
