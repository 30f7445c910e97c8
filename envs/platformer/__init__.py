"""Mario-like platformer on pymunk."""
