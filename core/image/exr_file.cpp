#include "image/exr_file.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "io/atomic_file.h"
#include "util/error.h"

namespace nefbm {

namespace {

constexpr int64_t kMaxPixels = int64_t{1} << 28;

// An Imf::OStream collecting the file's bytes; OpenEXR seeks back to fill in
// the line offset table, so writes may land inside what is already there.
class MemoryOStream : public Imf::OStream {
 public:
  explicit MemoryOStream(const std::string& name) : Imf::OStream(name.c_str()) {}

  void write(const char c[], int n) override {
    if (n <= 0) return;
    const size_t end = pos_ + static_cast<size_t>(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(bytes_.data() + pos_, c, static_cast<size_t>(n));
    pos_ = end;
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = static_cast<size_t>(pos); }

  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
  size_t pos_ = 0;
};

[[noreturn]] void write_failure(const std::string& path, const std::string& reason) {
  throw std::runtime_error("cannot write " + path + ": " + reason);
}

[[noreturn]] void input_error(const std::string& path, const std::string& message) {
  throw InputError(FileLocation{path, 0, 0}, "file", message);
}

std::vector<std::string> channel_names(const ExrLayer& layer) {
  const std::string prefix = layer.name.empty() ? std::string() : layer.name + ".";
  if (layer.channels == 1) return {prefix + "Y"};
  return {prefix + "R", prefix + "G", prefix + "B"};
}

// Opens the file (so that a missing or unreadable one is reported with the
// system's reason) and hands its header to `use`; any OpenEXR failure becomes
// an InputError.
template <class F>
auto with_input_file(const std::string& path, F&& use) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) input_error(path, "is a folder, not a file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) input_error(path, std::string("cannot open: ") + (errno ? std::strerror(errno) : "unknown error"));
  try {
    Imf::StdIFStream stream(in, path.c_str());
    Imf::InputFile file(stream);
    return use(file);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    input_error(path, std::string("not a readable OpenEXR file: ") + e.what());
  }
}

}  // namespace

void write_exr(const std::string& path, int width, int height, const std::vector<ExrLayer>& layers,
               const std::vector<std::pair<std::string, std::string>>& metadata) {
  if (width < 1 || height < 1)
    write_failure(path, "image size " + std::to_string(width) + "x" + std::to_string(height));
  if (layers.empty()) write_failure(path, "no layer to write");
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);

  Imf::Header header(width, height);
  header.compression() = Imf::ZIP_COMPRESSION;
  header.lineOrder() = Imf::INCREASING_Y;
  Imf::FrameBuffer frame;
  std::set<std::string> names;
  for (const ExrLayer& layer : layers) {
    const std::string label = layer.name.empty() ? "the beauty layer" : "layer \"" + layer.name + "\"";
    if (layer.channels != 1 && layer.channels != 3)
      write_failure(path, label + " has " + std::to_string(layer.channels) + " channels (1 or 3 allowed)");
    if (layer.data.size() != pixels * static_cast<size_t>(layer.channels))
      write_failure(path, label + " holds " + std::to_string(layer.data.size()) + " floats, " +
                              std::to_string(pixels * static_cast<size_t>(layer.channels)) + " expected");
    const size_t x_stride = sizeof(float) * static_cast<size_t>(layer.channels);
    const size_t y_stride = x_stride * static_cast<size_t>(width);
    const std::vector<std::string> channels = channel_names(layer);
    for (size_t c = 0; c < channels.size(); ++c) {
      if (!names.insert(channels[c]).second) write_failure(path, "channel " + channels[c] + " given twice");
      header.channels().insert(channels[c], Imf::Channel(Imf::FLOAT));
      frame.insert(channels[c], Imf::Slice::Make(Imf::FLOAT, layer.data.data() + c, header.dataWindow(),
                                                 x_stride, y_stride));
    }
  }
  std::set<std::string> keys;
  for (const auto& [name, value] : metadata) {
    if (!keys.insert(name).second) write_failure(path, "metadata \"" + name + "\" given twice");
    try {
      header.insert(name, Imf::StringAttribute(value));
    } catch (const std::exception& e) {
      write_failure(path, "metadata \"" + name + "\": " + e.what());
    }
  }

  MemoryOStream stream(path);
  try {
    Imf::OutputFile out(stream, header);  // its destructor writes the line offset table
    out.setFrameBuffer(frame);
    out.writePixels(height);
  } catch (const std::exception& e) {
    write_failure(path, e.what());
  }
  write_file_atomically(path, stream.bytes());
}

Image read_exr_rgb(const std::string& path) { return read_exr_layer(path, ""); }

Image read_exr_layer(const std::string& path, const std::string& layer) {
  return with_input_file(path, [&](Imf::InputFile& file) {
    const Imath::Box2i dw = file.header().dataWindow();
    const int64_t w = int64_t{dw.max.x} - dw.min.x + 1, h = int64_t{dw.max.y} - dw.min.y + 1;
    if (w < 1 || h < 1 || w * h > kMaxPixels)
      input_error(path, "data window " + std::to_string(w) + "x" + std::to_string(h) +
                            " is empty or too large");
    const std::string prefix = layer.empty() ? "" : layer + ".";
    const std::string r_name = prefix + "R", y_name = prefix + "Y";
    const Imf::ChannelList& channels = file.header().channels();
    const bool has_r = channels.findChannel(r_name) != nullptr, has_y = channels.findChannel(y_name) != nullptr;
    if (!has_r && !has_y) {
      std::string found;
      for (auto it = channels.begin(); it != channels.end(); ++it)
        found += (found.empty() ? "" : ", ") + std::string(it.name());
      input_error(path, "no " + r_name + " or " + y_name + " channel (channels: " +
                            (found.empty() ? std::string("none") : found) + ")");
    }

    Image image(static_cast<int>(w), static_cast<int>(h));
    const size_t x_stride = 3 * sizeof(float), y_stride = x_stride * static_cast<size_t>(w);
    Imf::FrameBuffer frame;
    bool has[3] = {true, false, false};
    if (has_r) {
      const char* rgb[3] = {"R", "G", "B"};
      for (int c = 0; c < 3; ++c) {
        has[c] = channels.findChannel(prefix + rgb[c]) != nullptr;
        if (has[c])
          frame.insert(prefix + rgb[c], Imf::Slice::Make(Imf::FLOAT, image.rgb.data() + c, dw, x_stride, y_stride));
      }
    } else {
      frame.insert(y_name, Imf::Slice::Make(Imf::FLOAT, image.rgb.data(), dw, x_stride, y_stride));
    }
    file.setFrameBuffer(frame);
    file.readPixels(dw.min.y, dw.max.y);
    for (size_t i = 0; i < image.rgb.size(); i += 3) {
      if (!has[1]) image.rgb[i + 1] = image.rgb[i];
      if (!has[2]) image.rgb[i + 2] = image.rgb[i];
    }
    return image;
  });
}

std::vector<std::pair<std::string, std::string>> read_exr_attributes(const std::string& path, const std::string& prefix) {
  return with_input_file(path, [&](Imf::InputFile& file) {
    std::vector<std::pair<std::string, std::string>> out;
    for (auto it = file.header().begin(); it != file.header().end(); ++it) {
      const std::string name = it.name();
      if (name.rfind(prefix, 0) != 0) continue;
      if (const auto* a = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) out.emplace_back(name, a->value());
    }
    return out;
  });
}

std::string read_exr_attribute(const std::string& path, const std::string& name) {
  return with_input_file(path, [&](Imf::InputFile& file) {
    const auto* a = file.header().findTypedAttribute<Imf::StringAttribute>(name);
    return a ? a->value() : std::string();
  });
}

}  // namespace nefbm
