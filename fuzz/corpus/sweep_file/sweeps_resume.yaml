# 40 runs of the short straight (speed x mass grid), long enough to be killed midway.
name: resume
base: short_straight.yaml
seeds: per_run
variations:
  - key: trajectory.speed_kmh
    grid: {start: 4, stop: 8, count: 8}
  - key: vehicle.mass
    grid: {start: 250, stop: 350, count: 5}
