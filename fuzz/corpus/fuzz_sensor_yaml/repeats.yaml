quantization: {step_rad: 1.0e-6}
drops: {probability: 0.02}
repeats: {probability: 0.06, burst_mean_samples: 2}
