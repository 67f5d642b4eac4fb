#!/usr/bin/python3
"""magav analyze against numpy on the same float64 file: wall time, peak memory, agreement.

Generates (or takes) a file of N little-endian float64 readings, then runs, each in its own process:
  1. magav analyze FILE --input-format f64 --rate R --taus octave --format json --stats
     adev,oadev,mdev,tdev,hdev,ohdev (the full octave suite with noise identification, EDF and
     chi-squared intervals; extra options after --, e.g. -- --no-psd --threads 2);
  2. numpy's overlapping ADEV alone, the way AllanTools computes it: the phase by cumsum, then for each
     octave m the vectorized second difference x[2m:] - 2 x[m:-m] + x[:-2m];
  3. one plain pass that sums the file: np.fromfile(FILE).sum(), timed inside its process (read + sum,
     without the interpreter's start).
Wall time and peak RSS come from wait4 (resource usage of each child). Prints the ratios and the largest
relative difference between magav's and numpy's oadev. Needs Debian's python3 and python3-numpy.

Example: scripts/compare-with-numpy.py --n 10000000 --magav build/host-release/host/cli/magav -- --no-psd
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

NUMPY_OADEV = r"""
import json, sys, time
import numpy as np
path, rate = sys.argv[1], float(sys.argv[2])
y = np.fromfile(path, dtype='<f8')
x = np.concatenate(([0.0], np.cumsum(y))) / rate
out = []
m = 1
while m <= len(y) // 2:
    d = x[2 * m:] - 2.0 * x[m:-m] + x[:-2 * m]
    tau = m / rate
    out.append([m, float(np.sqrt(np.sum(d * d) / (2.0 * tau * tau * len(d))))])
    m *= 2
json.dump(out, sys.stdout)
"""

PLAIN_SUM = r"""
import sys, time
import numpy as np
t = time.perf_counter()
s = np.fromfile(sys.argv[1], dtype='<f8').sum()
print(time.perf_counter() - t, s)
"""


def run(argv):
    """(wall seconds, peak RSS in MB, stdout) of one child process."""
    start = time.perf_counter()
    with tempfile.TemporaryFile() as out:
        process = subprocess.Popen(argv, stdout=out, stderr=subprocess.PIPE)
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.perf_counter() - start
        process.returncode = os.waitstatus_to_exitcode(status)
        err = process.stderr.read().decode()
        out.seek(0)
        text = out.read().decode()
    if process.returncode != 0:
        sys.exit(f"{argv[0]} failed ({process.returncode}): {err.strip()}")
    return wall, usage.ru_maxrss / 1024.0, text


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--file", help="existing float64 file (default: generate one)")
    parser.add_argument("--n", type=float, default=1e7, help="readings to generate (default 1e7)")
    parser.add_argument("--rate", type=float, default=1000.0)
    parser.add_argument("--magav", default="build/host-release/host/cli/magav")
    parser.add_argument("--stats", default="adev,oadev,mdev,tdev,hdev,ohdev")
    parser.add_argument("extra", nargs="*", help="more magav analyze options (after --)")
    args = parser.parse_args()

    import numpy as np
    path = args.file
    if path is None:
        path = os.path.join(tempfile.gettempdir(), f"magav-compare-{int(args.n)}.f64")
        if not os.path.exists(path) or os.path.getsize(path) != 8 * int(args.n):
            rng = np.random.default_rng(1)
            (48000.0 + rng.standard_normal(int(args.n))).astype('<f8').tofile(path + ".part")
            os.replace(path + ".part", path)
    n = os.path.getsize(path) // 8

    magav_argv = [args.magav, "analyze", path, "--input-format", "f64", "--rate", str(args.rate), "--taus", "octave",
                  "--format", "json", "--stats", args.stats] + args.extra
    run(magav_argv)  # once to warm the page cache for every contender alike
    magav_wall, magav_rss, magav_out = run(magav_argv)
    numpy_wall, numpy_rss, numpy_out = run([sys.executable, "-c", NUMPY_OADEV, path, str(args.rate)])
    sum_wall, sum_rss, sum_out = run([sys.executable, "-c", PLAIN_SUM, path])
    sum_inner = float(sum_out.split()[0])

    magav_oadev = {p["m"]: p["dev"] for p in json.loads(magav_out)["stats"]["oadev"]}
    numpy_oadev = dict(json.loads(numpy_out))
    common = sorted(set(magav_oadev) & set(numpy_oadev))
    rel = {m: abs(magav_oadev[m] - numpy_oadev[m]) / abs(magav_oadev[m]) for m in common}
    worst = max(common, key=lambda m: rel[m])
    # The same numpy computation with the mean removed first (the phase then keeps its digits): shows
    # which side the difference comes from.
    y = np.fromfile(path, dtype='<f8')
    x = np.concatenate(([0.0], np.cumsum(y - y.mean()))) / args.rate
    centred_rel = 0.0
    for m in common:
        d = x[2 * m:] - 2.0 * x[m:-m] + x[:-2 * m]
        tau = m / args.rate
        dev = float(np.sqrt(np.sum(d * d) / (2.0 * tau * tau * len(d))))
        centred_rel = max(centred_rel, abs(magav_oadev[m] - dev) / abs(dev))

    print(f"file: {path} ({n} float64 readings, {8 * n / 1e6:.0f} MB)")
    print(f"magav analyze ({args.stats}, CIs{', ' + ' '.join(args.extra) if args.extra else ''}):"
          f" {magav_wall * 1e3:9.1f} ms  peak RSS {magav_rss:8.1f} MB")
    print(f"numpy oadev alone (AllanTools style):  {numpy_wall * 1e3:9.1f} ms  peak RSS {numpy_rss:8.1f} MB")
    print(f"plain pass np.fromfile().sum():        {sum_inner * 1e3:9.1f} ms in-process"
          f" ({sum_wall * 1e3:.1f} ms with interpreter start), peak RSS {sum_rss:.1f} MB")
    print(f"speed-up over numpy oadev:       {numpy_wall / magav_wall:6.2f}x  (target >= 20x)")
    print(f"magav / plain summing pass:      {magav_wall / sum_inner:6.2f}x  (target <= 5x)")
    print(f"peak memory magav / numpy:       {magav_rss / numpy_rss:6.3f}   (target <= 0.25)")
    print(f"max relative difference of oadev over {len(common)} octave factors: {rel[worst]:.3g} (at m = {worst});"
          f" against numpy with the mean removed first: {centred_rel:.3g}")


if __name__ == "__main__":
    main()
