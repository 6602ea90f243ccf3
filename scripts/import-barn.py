#!/usr/bin/env python3
"""Import the 300 BARN worlds as scenario files (ours; run once by a maintainer).

    scripts/import-barn.py PATH/TO/the-barn-challenge [OUT_DIR]

PATH is a checkout of the BARN challenge repository (Daffan/the-barn-challenge, MIT licence,
Copyright (c) 2022 Zifan Xu). For each world_N.world of jackal_helper/worlds/BARN it runs
`apf import --convention barn` and writes OUT_DIR/world_N.json (OUT_DIR is required: the worlds are
the challenge's data, kept outside this repository; point `apf barn --dir` at it) with
one obstacle per line. OUT_DIR/index.json lists the worlds with the challenge's reference
path length (path_files/path_N.npy, read as the challenge's run.py does) and whether the
world is in the test set (index divisible by 6). OUT_DIR/dwa.json keeps the challenge's
published DWA runs (res/dwa_out.txt: world, success, collision, timeout, time).
Only the Python standard library is used (the .npy files are read by hand).
"""
import ast
import json
import math
import os
import struct
import subprocess
import sys

RADIUS = 0.075
INIT = (-2.25, 3.0)
GOAL = (-2.25, 13.0)


def read_npy(path):
    """A 2-column integer or float .npy array as a list of (x, y)."""
    with open(path, 'rb') as f:
        data = f.read()
    assert data[:6] == b'\x93NUMPY', f'{path}: not an .npy file'
    major = data[6]
    if major == 1:
        hlen = struct.unpack('<H', data[8:10])[0]
        start = 10
    else:
        hlen = struct.unpack('<I', data[8:12])[0]
        start = 12
    header = ast.literal_eval(data[start:start + hlen].decode('latin1'))
    descr, shape = header['descr'], header['shape']
    body = data[start + hlen:]
    fmt = {'<i8': 'q', '<i4': 'i', '<f8': 'd', '<f4': 'f', '<u8': 'Q', '<i2': 'h'}[descr]
    n = shape[0] * (shape[1] if len(shape) > 1 else 1)
    vals = struct.unpack('<' + fmt * n, body[:n * struct.calcsize(fmt)])
    if header.get('fortran_order'):
        vals = [v for pair in zip(vals[:shape[0]], vals[shape[0]:]) for v in pair]
    return [(vals[2 * i], vals[2 * i + 1]) for i in range(shape[0])]


def reference_length(npy):
    """The challenge's path length (run.py): grid path mapped to Gazebo, with start and goal."""
    r_shift = -RADIUS - (30 * RADIUS * 2)
    c_shift = RADIUS + 5
    pts = [(x * (RADIUS * 2) + r_shift, y * (RADIUS * 2) + c_shift) for x, y in read_npy(npy)]
    pts = [INIT] + pts + [GOAL]
    return sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))


def compact(scene):
    """Pretty JSON with one obstacle per line (a BARN world has 200-400 of them)."""
    obstacles = scene.pop('obstacles')
    text = json.dumps(scene, indent=2)
    rows = ',\n'.join('    ' + json.dumps(o, separators=(', ', ': ')) for o in obstacles)
    return text[:-2] + ',\n  "obstacles": [\n' + rows + '\n  ]\n}\n'


def main():
    if len(sys.argv) < 3:
        sys.exit('usage: scripts/import-barn.py CHALLENGE_CHECKOUT OUT_DIR  (OUT_DIR outside this repository, e.g. ../barn-worlds)')
    repo = sys.argv[1]
    out = sys.argv[2]
    apf = os.environ.get('APF', 'target/release/apf')
    worlds = os.path.join(repo, 'jackal_helper', 'worlds', 'BARN')
    os.makedirs(out, exist_ok=True)
    index = []
    for i in range(300):
        src = os.path.join(worlds, f'world_{i}.world')
        res = subprocess.run([apf, 'import', src, '--convention', 'barn', '--name', f'BARN world {i}'],
                             capture_output=True, text=True, check=True)
        scene = json.loads(res.stdout)
        count = len(scene['obstacles'])
        ref = reference_length(os.path.join(worlds, 'path_files', f'path_{i}.npy'))
        scene['description'] = (
            f'BARN world {i} (Perille et al. 2020; the BARN challenge, Daffan/the-barn-challenge, MIT '
            f'licence), imported with `apf import --convention barn`: {count} cylinders of '
            f'0.075 m. Start (-2.25, 3), goal (-2.25, 13), success within 1 m, the Jackal as a 0.27 m disc. '
            f'The challenge\'s reference path is {ref:.3f} m. '
            + ('Test set (index divisible by 6).' if i % 6 == 0 else 'Training set.'))
        with open(os.path.join(out, f'world_{i}.json'), 'w') as f:
            f.write(compact(scene))
        index.append({'world': i, 'file': f'world_{i}.json', 'obstacles': count,
                      'reference_length': round(ref, 6), 'test': i % 6 == 0})
    with open(os.path.join(out, 'index.json'), 'w') as f:
        json.dump({'source': 'Daffan/the-barn-challenge (MIT licence, Copyright (c) 2022 Zifan Xu)',
                   'convention': 'start (-2.25, 3), goal (-2.25, 13), success within 1 m; score = success * '
                                 'opt / clip(time, 2 opt, 8 opt), opt = reference_length / 2 m/s',
                   'worlds': index}, f, indent=1)
        f.write('\n')
    runs = []
    with open(os.path.join(repo, 'res', 'dwa_out.txt')) as f:
        for line in f:
            w, s, c, t, time, _ = line.split()
            runs.append({'world': int(w), 'success': s == '1', 'collision': c == '1', 'timeout': t == '1',
                         'time': float(time)})
    with open(os.path.join(out, 'dwa.json'), 'w') as f:
        json.dump({'source': 'res/dwa_out.txt of Daffan/the-barn-challenge: the challenge\'s DWA baseline '
                             '(move_base DWA, Jackal in Gazebo), 10 runs on each of the 50 test worlds',
                   'runs': runs}, f, indent=0)
        f.write('\n')
    print(f'wrote {len(index)} worlds, index.json and dwa.json to {out}')


if __name__ == '__main__':
    main()
