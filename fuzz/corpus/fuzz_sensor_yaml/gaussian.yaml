noise: {kind: gaussian, sigma_rad: 0.001}
