# Cross-compiling for 64-bit ARM with Debian's cross toolchain (g++-aarch64-linux-gnu): the
# controller library, and the chair's runtime (WHEELTWIN_LAYERS=runtime) with Debian's arm64
# packages installed through multiarch (dpkg --add-architecture arm64; libsodium-dev:arm64,
# libyaml-cpp0.7:arm64). The C and C++ runtime come from /usr/aarch64-linux-gnu, multiarch
# libraries from /usr/lib/aarch64-linux-gnu; header-only packages (Eigen) and CMake package
# files may come from the host. Executables run under qemu-aarch64 (qemu-user) through
# CMAKE_CROSSCOMPILING_EMULATOR (ctest, gtest_discover_tests), with the run-time loader and C
# library of the multiarch libc6:arm64: with -L /usr/aarch64-linux-gnu, qemu would take the
# cross toolchain's ld-linux-aarch64.so.1 (libc6-arm64-cross) while the libraries in
# /lib/aarch64-linux-gnu bring another build of libc.so.6, and a loader with a foreign libc
# hangs at the first thread (measured with wheeltwin-controller).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# "/" as a second root: find_library and find_package search /usr/lib/aarch64-linux-gnu (the
# multiarch libraries) but never the host's /usr/lib/x86_64-linux-gnu
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

# pkg-config (libsodium) reads the arm64 .pc files only
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /)
