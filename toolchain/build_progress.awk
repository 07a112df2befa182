# Condenses bootstrap + configure + ninja output to a few progress lines
# (toolchain/syncarm quiet_build): what is being installed, configured and
# built, with ninja's [n/N] at every 5 % step and at the end. A build with
# nothing to do prints nothing.
/^bootstrap: installing / {
  n = split(substr($0, 23), pkgs, " ")
  printf "syncarm: installing %d Debian packages (apt-get, with their dependencies)...\n", n
  fflush(); next
}
/^bootstrap: / { print "syncarm: " substr($0, 12); fflush(); next }
/^Setting up / {
  set_up++
  if (set_up % 25 == 0) { printf "syncarm:   %d packages set up\n", set_up; fflush() }
  next
}
/^syncarm: configuring / { print; fflush(); next }
/^\[[0-9]+\/[0-9]+\] / {
  split(substr($1, 2, length($1) - 2), nm, "/")
  done = nm[1] + 0; total = nm[2] + 0
  step = int(20 * done / total)
  if (step > last_step || done == total) {
    what = $0; sub(/^\[[0-9]+\/[0-9]+\] /, "", what)
    sub(/^Building CXX object /, "compiling ", what); sub(/^Linking CXX /, "linking ", what)
    sub(/CMakeFiles\/[^\/]*\.dir\//, "", what); sub(/\.o$/, "", what)
    printf "syncarm: building [%d/%d] %3d%% %s\n", done, total, int(100 * done / total), what
    fflush(); last_step = step
  }
  next
}
