# benchmarks: one program per module
omnisteer_add_benchmark(kinematics_bench SOURCES kinematics_bench.cc DEPS omnisteer::kinematics)

# tyre: Magic Formula evaluation and relaxation step (run from the project root)
omnisteer_add_benchmark(tyre_bench SOURCES tyre_bench.cc DEPS omnisteer::plant)

# trajectory: reference build (clothoid half circle, 100-waypoint route) and table queries
omnisteer_add_benchmark(trajectory_bench SOURCES trajectory_bench.cc DEPS omnisteer::trajectory)

# road: At() and a 5-sample enveloped height on a rough road, building a 500 m class C road
omnisteer_add_benchmark(road_bench SOURCES road_bench.cc DEPS omnisteer::plant)

# vehicle: one step of the four-wheel model (combined slip, relaxation), flat and rough road
omnisteer_add_benchmark(vehicle_bench SOURCES vehicle_bench.cc DEPS omnisteer::plant)

# io: numbers as text, FormatGeneral9 against std::to_chars (9 significant digits)
omnisteer_add_benchmark(io_bench SOURCES io_bench.cc DEPS omnisteer::io)

# a whole design study (full acceleration, 20 s) through the run loop, with and without output
omnisteer_add_benchmark(run_bench SOURCES run_bench.cc DEPS omnisteer::io)
# BM_CliRunDefault starts the omnisteer program itself (start-up included)
add_dependencies(run_bench omnisteer)
target_compile_definitions(run_bench PRIVATE OMNISTEER_CLI="$<TARGET_FILE:omnisteer>")

# tracking: one twist-controller step (geometric / integrated body angle) and one locator step
omnisteer_add_benchmark(tracking_bench SOURCES tracking_bench.cc DEPS omnisteer::tracking)

# wheel_control: steering and wheel-speed controllers with their observers, one wheel and four
omnisteer_add_benchmark(wheel_control_bench SOURCES wheel_control_bench.cc DEPS omnisteer::wheel_control)

# motion_control: one step of the composed motion controller (twist, IK, 4 × steering and wheel control)
omnisteer_add_benchmark(motion_control_bench SOURCES motion_control_bench.cc DEPS omnisteer::motion_control)

# sweep: runs/s of the default manoeuvre with 1 and 2 threads, and a run's cost outside the
# simulation (bench/sweep_throughput.sh measures 1 and 2 MPI ranks)
omnisteer_add_benchmark(sweep_bench SOURCES sweep_bench.cc DEPS omnisteer::sweep)
