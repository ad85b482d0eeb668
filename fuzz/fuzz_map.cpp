// Fuzzes the map loader the way `gvdx explore --map FILE.yaml` reaches it (chooseMap ->
// loadMap -> largestClearancePose), in memory: the input is the YAML text, a NUL byte, then the
// image bytes (PGM/PPM/PNG, detected by magic bytes). loadMap is exactly parseMapYaml +
// readMapImage (file read + decodeMapImage) + mapImageToGrid; the file read is left out so that
// the fuzzed `image:` key cannot make the target read arbitrary files of the machine.
//
// Oracle: every input either throws InputError or gives a grid whose size matches the image,
// whose cells all lie in -1..100 (-1 unknown, 0..100 occupancy; trinary gives -1, 0, 100 only),
// and whose default start (when it has a free cell) lies in
// a free cell of the map (free as World and the simulator classify cells).

#include "targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return gvdx::fuzz::mapTarget(data, size);
}
