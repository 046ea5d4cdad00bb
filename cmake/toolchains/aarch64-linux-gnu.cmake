# Cross-compiling for a 64-bit ARM robot computer (aarch64 Linux) with Debian's
# g++-aarch64-linux-gnu; the test programs run under qemu-user (package qemu-user), which finds
# the target's C and C++ runtime in /usr/aarch64-linux-gnu. Used by the `aarch64` preset.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
# Eigen is header-only: its headers and package config are the host's (/usr/include/eigen3,
# /usr/share/eigen3/cmake); no library of the host is linked.
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
find_program(OMNISTEER_QEMU_AARCH64 qemu-aarch64)
if(OMNISTEER_QEMU_AARCH64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${OMNISTEER_QEMU_AARCH64} -L /usr/aarch64-linux-gnu)
endif()
