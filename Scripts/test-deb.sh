#!/usr/bin/env bash
# The Debian package as a user gets it: builds it in the build folder (cpack -G DEB, after
# Scripts/setup.sh), installs it with `apt-get install ./affineoctree_*.deb`, then, with no
# PV_PLUGIN_PATH and no PYTHONPATH to the package:
#   - pvpython: ParaView loaded the plugin at start-up from /usr, LoadDistributedPlugin finds it by
#     name, and the plugin round trip (encode, SaveData .aoc, read back, both modes) passes;
#   - /usr/bin/python3: `import affineoctree` comes from /usr and the VTK example round trips;
#   - the ParaView GUI has the plugin at start-up and runs the GUI walk;
#   - find_package(AffineOctree) finds the package's CMake files (Examples/ builds and runs);
# then removes the package and checks that the plugin link and the Python package are gone.
# Runs as root (apt-get). CI runs it on a fresh machine (.ci/run).
#
# AOC_DEB_ISOLATED=1 runs it in a private mount namespace over throw-away overlays of /usr, /etc
# and /var, so that the machine's installed packages are the same afterwards (on a shared machine,
# where other builds would otherwise load the installed plugin meanwhile).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${AOC_BUILD_DIR:-$root/build}"

if [[ "${AOC_DEB_ISOLATED:-0}" == 1 && -z "${AOC_DEB_OVERLAYS:-}" ]]; then
  overlays="$(mktemp -d)"
  status=0
  AOC_DEB_OVERLAYS="$overlays" unshare --mount --propagation private bash "${BASH_SOURCE[0]}" || status=$?
  rm -rf "$overlays"
  exit "$status"
fi
if [[ -n "${AOC_DEB_OVERLAYS:-}" ]]; then
  for directory in usr etc var; do
    mkdir -p "$AOC_DEB_OVERLAYS/$directory/upper" "$AOC_DEB_OVERLAYS/$directory/work"
    mount -t overlay overlay -o "lowerdir=/$directory,upperdir=$AOC_DEB_OVERLAYS/$directory/upper,workdir=$AOC_DEB_OVERLAYS/$directory/work" "/$directory"
  done
fi

bash "$root/Scripts/setup.sh"
cd "$build"
rm -f packages/affineoctree_*.deb
cpack -G DEB
package=("$build"/packages/affineoctree_*.deb)
work="$build/Testing/Deb"
rm -rf "$work"
mkdir -p "$work"

export DEBIAN_FRONTEND=noninteractive
unset PV_PLUGIN_PATH PV_PLUGIN_CONFIG_FILE PYTHONPATH
trap 'apt-get remove -y affineoctree >/dev/null 2>&1 || true' EXIT
apt-get install -y "${package[0]}"

echo "test-deb: pvpython"
PYTHONPATH="$root/Examples/Python" pvpython "$root/Testing/Python/TestAffineOctreePlugin.py" \
  --installed=/usr "$work/pvpython"

echo "test-deb: /usr/bin/python3"
/usr/bin/python3 -c "import affineoctree, os, sys
path = os.path.realpath(affineoctree.__file__)
sys.exit(0 if path.startswith('/usr/lib/') else 'affineoctree imported from ' + path)"
/usr/bin/python3 "$root/Examples/Python/encode_with_vtk.py" "$work/python3.aoc"

echo "test-deb: aoctree"
# The installed tool finds its VTK formats module (aoctree-vtk.so, loaded only for VTK formats)
# where the package put it.
/usr/bin/aoctree decode "$work/python3.aoc" "$work/cli.npz"
/usr/bin/aoctree decode "$work/python3.aoc" "$work/cli.pvd"
/usr/bin/aoctree encode "$work/cli.pvd" "$work/cli.aoc"
[[ -s "$work/cli.npz" && -s "$work/cli.aoc" ]] ||
  { echo "test-deb: the installed aoctree wrote no .npz or .aoc" >&2; exit 1; }

echo "test-deb: ParaView GUI"
AOC_GUI_RESULT="$work/gui/result.txt" AOC_GUI_OUTPUT="$work/gui" \
  PYTHONPATH="$root/Scripts:$root/Examples/Python:$root/Testing/Python" \
  cmake -DXVFB_RUN="$(command -v xvfb-run)" -DPARAVIEW="$(command -v paraview)" \
  -DPARAVIEW_VERSION="$(pvpython -c 'from paraview.servermanager import vtkSMProxyManager as m
print("%d.%d.%d" % (m.GetVersionMajor(), m.GetVersionMinor(), m.GetVersionPatch()))' | tail -n 1)" \
  -DSCRIPT="$root/Testing/Python/TestAffineOctreeGUI.py" -DRESULT="$work/gui/result.txt" \
  -DOUTPUT="$work/gui" -P "$root/Testing/Python/RunGUITest.cmake"

echo "test-deb: find_package(AffineOctree) from /usr"
cmake -S "$root/Examples" -B "$work/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release >"$work/examples.log" 2>&1 ||
  { cat "$work/examples.log"; exit 1; }
grep -q "^AffineOctree_DIR:PATH=/usr/lib/cmake/AffineOctree$" "$work/examples/CMakeCache.txt" ||
  { echo "test-deb: Examples/ did not find the package's AffineOctreeConfig.cmake" >&2; exit 1; }
cmake --build "$work/examples"
"$work/examples/AffineOctreeExample" "$work/example_cxx.aoc"

echo "test-deb: removing the package"
trap - EXIT
apt-get remove -y affineoctree
if [[ -e /usr/bin/plugins/AffineOctree ]] || /usr/bin/python3 -c "import affineoctree" 2>/dev/null; then
  echo "test-deb: the package left its plugin link or Python package behind" >&2
  exit 1
fi
echo "test-deb: passed"
