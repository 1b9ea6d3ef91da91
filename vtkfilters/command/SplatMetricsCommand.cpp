namespace splat {}
