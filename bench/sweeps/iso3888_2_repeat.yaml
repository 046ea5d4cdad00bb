# Throughput of `omnisteer sweep`: the default manoeuvre (ISO 3888-2, robot mode, 30 km/h)
# 48 times. The varied `seed` changes nothing in this noise-free, flat-road scenario, so every run
# does the same work and runs/s compares process counts fairly (bench/sweep_throughput.sh).
name: iso3888_2_repeat
base: ../../scenarios/thesis/iso3888_2_robot.yaml
variations:
  - key: seed
    grid: {start: 1, stop: 48, count: 48}
