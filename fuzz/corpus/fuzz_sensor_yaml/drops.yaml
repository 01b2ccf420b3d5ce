noise: {kind: none}
drops: {probability: 0.05, burst_mean_samples: 3}
timestamp_jitter_s: 0.0001
