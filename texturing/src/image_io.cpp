// tessera/texturing/image_io.h over the OpenImageIO module's C table.
#include "tessera/texturing/image_io.h"

#include <cstdlib>

#include "image_io_module.h"
#include "pixel_formats.h"

namespace tessera::tex {
namespace {

// The C description of a layout; points into `layout` and the two vectors it fills.
TesseraImageDesc describe(const ImageLayout& layout, std::vector<const char*>& names,
                          std::vector<TesseraAttribute>& attributes) {
  for (const std::string& name : layout.channelNames) names.push_back(name.c_str());
  for (const ImageAttribute& a : layout.attributes) {
    TesseraAttribute& c = attributes.emplace_back(TesseraAttribute{a.name.c_str(), nullptr, 0});
    if (const auto* s = std::get_if<std::string>(&a.value)) {
      c.stringValue = s->c_str();
    } else {
      c.intValue = std::get<int>(a.value);
    }
  }
  return {layout.width,
          layout.height,
          layout.channels,
          detail::modulePixelFormat(layout.format),
          names.empty() ? nullptr : names.data(),
          attributes.data(),
          static_cast<int32_t>(attributes.size())};
}

}  // namespace

struct ImageReader::Handle {
  const TesseraImageIoTable& table;
  TesseraImageReader* reader;
};

std::unique_ptr<ImageReader> ImageReader::openFile(const std::string& path, std::string& error,
                                                   bool unassociatedAlpha) {
  const TesseraImageIoTable& t = detail::imageIoTable();
  TesseraImageReader* r = t.openFile(path.c_str(), unassociatedAlpha ? 1 : 0);
  if (r == nullptr) {
    error = detail::imageIoError(t);
    return nullptr;
  }
  return std::unique_ptr<ImageReader>(new ImageReader(new Handle{t, r}));
}

std::unique_ptr<ImageReader> ImageReader::openMemory(const void* bytes, std::size_t size,
                                                     const std::string& formatName,
                                                     std::string& error) {
  const TesseraImageIoTable& t = detail::imageIoTable();
  TesseraImageReader* r = t.openMemory(bytes, size, formatName.c_str());
  if (r == nullptr) {
    error = detail::imageIoError(t);
    return nullptr;
  }
  return std::unique_ptr<ImageReader>(new ImageReader(new Handle{t, r}));
}

ImageReader::~ImageReader() {
  close();
  delete handle_;
}

void ImageReader::close() {
  if (handle_->reader != nullptr) handle_->table.closeReader(handle_->reader);
  handle_->reader = nullptr;
}

ImageInfo ImageReader::info() const {
  TesseraImageSpec s{};
  handle_->table.spec(handle_->reader, &s);
  return {s.width,
          s.height,
          s.depth,
          s.channels,
          detail::pixelFormatOfModule(s.format),
          s.uniformFormat != 0,
          static_cast<std::size_t>(s.pixelBytes)};
}

bool ImageReader::seekLevel(int miplevel) {
  return handle_->table.seekLevel(handle_->reader, miplevel) != 0;
}

int ImageReader::channelIndex(const std::string& name) const {
  return handle_->table.channelIndex(handle_->reader, name.c_str());
}

std::string ImageReader::stringAttribute(const std::string& name) const {
  const char* value = handle_->table.stringAttribute(handle_->reader, name.c_str());
  return value ? value : "";
}

int ImageReader::intAttribute(const std::string& name, int fallback) const {
  return handle_->table.intAttribute(handle_->reader, name.c_str(), fallback);
}

bool ImageReader::readLevel(int miplevel, int channels, PixelFormat format, void* pixels,
                            std::string& error) {
  if (handle_->table.readLevel(handle_->reader, miplevel, channels,
                               detail::modulePixelFormat(format), pixels))
    return true;
  error = detail::imageIoError(handle_->table);
  return false;
}

bool hasImageWriter(const std::string& path) {
  return detail::imageIoTable().hasWriter(path.c_str()) != 0;
}

EncodeResult encodeImage(const std::string& path, const ImageLayout& layout, const void* pixels,
                         std::vector<unsigned char>& bytes, std::string& error) {
  const TesseraImageIoTable& t = detail::imageIoTable();
  std::vector<const char*> names;
  std::vector<TesseraAttribute> attributes;
  const TesseraImageDesc desc = describe(layout, names, attributes);
  TesseraBytes encoded{nullptr, 0};
  switch (t.encode(path.c_str(), &desc, pixels, &encoded)) {
    case TESSERA_ENCODE_OK:
      break;
    case TESSERA_ENCODE_NO_WRITER:
      return EncodeResult::NoWriter;
    case TESSERA_ENCODE_NO_MEMORY:
      return EncodeResult::NoMemoryWriter;
    default:
      error = detail::imageIoError(t);
      return EncodeResult::Failed;
  }
  try {
    bytes.assign(encoded.data, encoded.data + encoded.size);
  } catch (...) {
    t.freeBytes(&encoded);
    throw;
  }
  t.freeBytes(&encoded);
  return EncodeResult::Ok;
}

bool writeImageFile(const std::string& path, const ImageLayout& layout, const void* pixels,
                    std::string& error) {
  const TesseraImageIoTable& t = detail::imageIoTable();
  std::vector<const char*> names;
  std::vector<TesseraAttribute> attributes;
  const TesseraImageDesc desc = describe(layout, names, attributes);
  if (t.writeFile(path.c_str(), &desc, pixels)) return true;
  error = detail::imageIoError(t);
  return false;
}

std::string imageIoLibraryVersion() {
  return detail::imageIoTable().libraryVersion();
}

}  // namespace tessera::tex
