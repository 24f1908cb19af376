#pragma once
// OpenEXR files: one single-part scanline file, FLOAT channels, ZIP
// compression, rows top to bottom (INCREASING_Y), data window = display window
// = (0, 0) to (width - 1, height - 1).
//
// Channel names, layer by layer:
//   layer ""      with 3 channels -> R, G, B      (the beauty)
//   layer ""      with 1 channel  -> Y
//   layer "name"  with 3 channels -> name.R, name.G, name.B
//   layer "name"  with 1 channel  -> name.Y      (e.g. depth.Y, count.Y)
// A single channel is always Y, OpenEXR's name for one luminance-like value,
// whatever it measures; the layer name says what (depth in scene units, a
// sample count, ...).

#include <string>
#include <utility>
#include <vector>

#include "image/image.h"

namespace nefbm {

struct ExrLayer {
  std::string name;         // "" for the beauty; otherwise the channel prefix, e.g. "variance"
  int channels = 3;         // 1 or 3
  std::vector<float> data;  // channels * width * height floats, interleaved, row-major, row 0 at the top
};

// Writes `layers` and `metadata` (name, value) as string attributes. Atomic:
// the file is encoded in memory, then written with write_file_atomically, so
// the final name holds either the old file or the complete new one and no
// temporary is left behind. Throws std::runtime_error naming the path and the
// reason: a layer whose size is not channels * width * height, channels not 1
// or 3, two layers giving the same channel name, no layer, a size below 1, a
// metadata name given twice or clashing with a standard attribute of another
// type (e.g. "compression"), or the system's reason the file cannot be written.
void write_exr(const std::string& path, int width, int height, const std::vector<ExrLayer>& layers,
               const std::vector<std::pair<std::string, std::string>>& metadata);

// The beauty as an Image of linear values: R, G, B; a missing G or B is a copy
// of R; a file with Y and no R is gray (Y in all three). Any pixel type is
// converted to float; the data window's size is the image's size, its origin
// dropped. Throws InputError (field "file", location the path) for a missing
// or unreadable file, a file OpenEXR cannot read, one with neither R nor Y, or
// more than 2^28 pixels.
Image read_exr_rgb(const std::string& path);

// Another layer as an Image: name.R, name.G, name.B (or name.Y in all three),
// e.g. "variance" or "count"; "" is the beauty, as read_exr_rgb. Throws as
// read_exr_rgb does, naming the channels the file has when the layer is not there.
Image read_exr_layer(const std::string& path, const std::string& layer);

// Every string attribute whose name starts with `prefix` (e.g. "nefbm."), in
// the header's order (by name). Throws as read_exr_rgb does.
std::vector<std::pair<std::string, std::string>> read_exr_attributes(const std::string& path, const std::string& prefix);

// The string attribute `name` of the file's header, "" when there is none or
// it is not a string. Throws InputError as read_exr_rgb does for a file that
// cannot be read.
std::string read_exr_attribute(const std::string& path, const std::string& name);

}  // namespace nefbm
