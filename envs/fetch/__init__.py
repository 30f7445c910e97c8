"""Robot fetch task on pymunk."""
