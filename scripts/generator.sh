# Sourced by the build scripts: generator_for DIR prints "-G Ninja" for a new
# build directory when ninja is installed, nothing otherwise (an existing
# directory keeps the generator it was configured with).
generator_for() {
  if [ ! -f "$1/CMakeCache.txt" ] && command -v ninja >/dev/null; then echo "-G Ninja"; fi
}
