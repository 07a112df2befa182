# Cross build for the flight computer: aarch64 Linux with Debian's
# g++-aarch64-linux-gnu and the arm64 multiarch libraries (Cyclone DDS,
# libsodium, tinyxml2, gtest, benchmark under /usr/lib/aarch64-linux-gnu;
# toolchain/bootstrap --cross installs them). Executables run here under
# qemu-user (CMAKE_CROSSCOMPILING_EMULATOR), so ctest and gtest discovery work
# (docs/cross-build.md).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(SYNCARM_CROSS_TRIPLE aarch64-linux-gnu)

set(CMAKE_C_COMPILER ${SYNCARM_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${SYNCARM_CROSS_TRIPLE}-g++)

# Multiarch: arm64 libraries and pkg-config files live beside the host's,
# under the triple; headers are shared in /usr/include (arch-independent).
set(CMAKE_LIBRARY_ARCHITECTURE ${SYNCARM_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH /usr/${SYNCARM_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${SYNCARM_CROSS_TRIPLE}/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")

# qemu-user runs the test binaries with the arm64 multiarch loader and libc
# (libc6:arm64, /lib/ld-linux-aarch64.so.1): -L / so the prefix is the root.
# Not -L /usr/aarch64-linux-gnu: there the loader is the cross package's
# (glibc 2.36-8) and libc.so.6 falls through to libc6:arm64's (2.36-9+deb12uN),
# and a fork()ed child spins forever in that mix. Nor no -L: Debian's default
# prefix /etc/qemu-binfmt/aarch64 may point at the cross one.
find_program(SYNCARM_QEMU_AARCH64 qemu-aarch64 REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR ${SYNCARM_QEMU_AARCH64};-L;/)
