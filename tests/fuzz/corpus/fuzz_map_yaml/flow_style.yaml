{image: m.png, resolution: 0.1, origin: [0, 0, 0.5], negate: 1}
