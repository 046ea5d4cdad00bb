# benchmarks: one program per module
omnisteer_add_benchmark(kinematics_bench SOURCES kinematics_bench.cc DEPS omnisteer::kinematics)

# tyre: Magic Formula evaluation and relaxation step (run from the project root)
omnisteer_add_benchmark(tyre_bench SOURCES tyre_bench.cc DEPS omnisteer::plant)

# trajectory: reference build (clothoid half circle, 100-waypoint route) and table queries
omnisteer_add_benchmark(trajectory_bench SOURCES trajectory_bench.cc DEPS omnisteer::trajectory)

# road: At() and a 5-sample enveloped height on a rough road, building a 500 m class C road
omnisteer_add_benchmark(road_bench SOURCES road_bench.cc DEPS omnisteer::plant)
