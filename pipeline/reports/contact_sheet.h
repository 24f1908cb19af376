#pragma once
// The nightly catalog's contact sheet: renders on a grid, each scaled to a
// common cell and labelled underneath ("0901 Gloss Paint on Metal") in white
// on a dark strip, written as a tone-mapped PNG and a linear EXR.

#include <string>
#include <vector>

#include "image/image.h"

namespace nefbm {

struct LabelledImage {
  std::string label;  // UTF-8; truncated with an ellipsis when too long for the cell
  Image image;        // linear RGB, any size
};

struct ContactSheetLayout {
  int columns = 4;
  int cell_width = 256, cell_height = 256;  // px; each image is scaled to fit, aspect kept, centred
  int label_height = 26;                    // px, the strip under each cell
  int gap = 4;                              // px between cells and around the sheet
  // The PNG preview's exposure. The strips and labels are stored as the linear
  // values that this exposure's tone curve shows as dark grey and white.
  double exposure = 1.0;
};

// The sheet as a linear image: ceil(n / columns) rows of cells (a partly empty
// last row), background and strips dark grey. Scaling is a box filter when
// shrinking, bilinear when enlarging. Deterministic: the same inputs give the
// same values. Throws std::invalid_argument for no image, an empty one, or a
// layout with a size or column count below 1 (gap below 0).
Image contact_sheet(const std::vector<LabelledImage>& images, const ContactSheetLayout& layout);

// contact_sheet() as a PNG (write_png_preview at layout.exposure) and an EXR
// (beauty only, with the labels as nefbm.contact_sheet.labels, one a line).
// Both atomic.
void write_contact_sheet(const std::string& png_path, const std::string& exr_path,
                         const std::vector<LabelledImage>& images, const ContactSheetLayout& layout);

}  // namespace nefbm
