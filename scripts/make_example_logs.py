#!/usr/bin/env python3
"""Writes the example joint-position logs in examples/logs/ (used by docs and `estbench apply`).

Six Jaco2-like joints swing sinusoidally about a working pose, within the arm's joint speed
limits (0.63 rad/s for joints 1-3, 0.84 rad/s for joints 4-6), sampled at a fixed rate with
seeded uniform noise on [-d, d] (the seed paper's d = 0.026 rad by default). Two files:

  wave_plain.csv     t,q1..q6 (s, rad)
  wave_rostopic.csv  the same motion as `rostopic echo -p /joint_states` writes it: integer
                     nanosecond times, Kinova joint names, and three dropped messages (seq gaps)

The same arguments give the same bytes. Run: scripts/make_example_logs.py [--help]
"""
import argparse
import math
import pathlib
import random

# Per joint: centre (rad), amplitude (rad), frequency (Hz), phase (rad). Peak speeds
# 2*pi*f*A: 0.47, 0.30, 0.57, 0.79, 0.79, 0.75 rad/s, under the limits above.
JOINTS = [
    (4.80, 0.15, 0.50, 0.0),
    (2.90, 0.12, 0.40, 0.7),
    (1.00, 0.15, 0.60, 1.4),
    (4.20, 0.25, 0.50, 2.1),
    (1.40, 0.18, 0.70, 2.8),
    (1.30, 0.15, 0.80, 3.5),
]
JOINT_NAMES = [f"j2n6s300_joint_{j + 1}" for j in range(len(JOINTS))]
DROPPED_SEQ_OFFSETS = {101, 175, 176}  # messages lost between publisher and rosbag
EPOCH_NS = 1_700_000_000_000_000_000    # first header stamp


def position_rad(joint, t_s):
    centre, amplitude, frequency_hz, phase = JOINTS[joint]
    return centre + amplitude * math.sin(2.0 * math.pi * frequency_hz * t_s + phase)


def samples(rate_hz, duration_s, noise_bound_rad, seed):
    """(k, t_s, noisy positions) for every sample k, from one seeded generator."""
    noise = random.Random(seed)
    count = int(round(duration_s * rate_hz)) + 1
    for k in range(count):
        t_s = k / rate_hz
        yield k, t_s, [position_rad(j, t_s) + noise.uniform(-noise_bound_rad, noise_bound_rad)
                       for j in range(len(JOINTS))]


def write_plain(path, rows):
    with open(path, "w", newline="\n") as out:
        out.write("t," + ",".join(f"q{j + 1}" for j in range(len(JOINTS))) + "\n")
        for _, t_s, q in rows:
            out.write(repr(t_s) + "," + ",".join(repr(v) for v in q) + "\n")


def write_rostopic(path, rows, rate_hz, seed):
    period_ns = round(1e9 / rate_hz)
    latency = random.Random(seed + 1)  # rostopic's receipt time lags the stamp by 1-3 ms
    with open(path, "w", newline="\n") as out:
        out.write("%time,field.header.seq,field.header.stamp,field.header.frame_id,"
                  + ",".join(f"field.name{j}" for j in range(len(JOINTS))) + ","
                  + ",".join(f"field.position{j}" for j in range(len(JOINTS))) + "\n")
        for k, _, q in rows:
            if k in DROPPED_SEQ_OFFSETS:
                continue
            stamp_ns = EPOCH_NS + k * period_ns
            receipt_ns = stamp_ns + latency.randint(1_000_000, 3_000_000)
            out.write(f"{receipt_ns},{1000 + k},{stamp_ns},,"
                      + ",".join(JOINT_NAMES) + "," + ",".join(repr(v) for v in q) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rate-hz", type=float, default=50.0, help="sampling rate (default 50)")
    parser.add_argument("--duration-s", type=float, default=6.0, help="length (default 6 s)")
    parser.add_argument("--noise-bound-rad", type=float, default=0.026,
                        help="uniform noise bound d in rad (default 0.026)")
    parser.add_argument("--seed", type=int, default=20240611, help="noise seed")
    parser.add_argument("--out-dir", type=pathlib.Path,
                        default=pathlib.Path(__file__).resolve().parent.parent / "examples" / "logs")
    args = parser.parse_args()
    args.out_dir.mkdir(parents=True, exist_ok=True)
    rows = list(samples(args.rate_hz, args.duration_s, args.noise_bound_rad, args.seed))
    write_plain(args.out_dir / "wave_plain.csv", rows)
    write_rostopic(args.out_dir / "wave_rostopic.csv", rows, args.rate_hz, args.seed)
    print(f"wrote {len(rows)} samples x {len(JOINTS)} joints to {args.out_dir}")


if __name__ == "__main__":
    main()
