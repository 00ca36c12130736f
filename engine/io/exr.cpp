#include "io/exr.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>
#include <ImfTestFile.h>
#include <half.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>

#include "core/diagnostics.hpp"
#include "core/printable.hpp"  // names and library messages can carry bytes from a corrupt file
#include "io/atomic_file.hpp"
#include "io/exr_header.hpp"

namespace vrg::io {

namespace {

// A header can claim any size; refuse what no graph can hold before allocating, so a corrupt or hostile file gives an
// input error instead of gigabytes read and then refused. 16384² pixels is 4 GiB as RGBA floats.
constexpr int64_t kMaxSide = kMaxImageSide;
constexpr int64_t kMaxPixels = kMaxSide * kMaxSide;

// `rest` starts with ": " or " has ...", so both message shapes of the contract read naturally.
[[noreturn]] void input_error(const std::string& path, const std::string& rest) {
  throw InputError("input '" + path + "'" + rest);
}

// What the OS and the first bytes say, checked before OpenEXR sees the file: its own messages for these cases are
// less direct ("Cannot read image file ... No such file or directory").
void check_input_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) input_error(path, ": file not found");
    input_error(path, ": " + std::string(std::strerror(errno)));
  }
  if (S_ISDIR(st.st_mode)) input_error(path, ": is a folder, not a file");
  // A FIFO or device would block the read below or never end: the contract allows no hang on any input.
  if (!S_ISREG(st.st_mode)) input_error(path, ": not a regular file");
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) input_error(path, ": cannot read (" + std::string(std::strerror(errno)) + ")");
  unsigned char magic[4] = {};
  ssize_t n = ::read(fd, magic, sizeof magic);
  ::close(fd);
  if (n == 0) input_error(path, ": not an OpenEXR file (the file is empty)");
  static constexpr unsigned char kMagic[4] = {0x76, 0x2f, 0x31, 0x01};
  if (n != 4 || std::memcmp(magic, kMagic, 4) != 0)
    input_error(path, ": not an OpenEXR file (it does not start with the OpenEXR magic number)");
  bool tiled = false, deep = false, multipart = false;
  if (!Imf::isOpenExrFile(path.c_str(), tiled, deep, multipart))
    input_error(path, ": not a readable OpenEXR file (truncated header, or unsupported version or flags)");
  if (deep) input_error(path, ": deep OpenEXR images are not supported");
  if (const std::string problem = exr_header_problem(path); !problem.empty()) input_error(path, printable(problem));
}

// Runs f, turning whatever OpenEXR throws into the error kinds of the contract.
template <class F>
auto guarded_read(const std::string& path, F&& f) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const RuntimeFailure&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw RuntimeFailure("input '" + path + "': out of memory");
  } catch (const std::exception& e) {  // Iex::BaseExc derives from std::exception
    input_error(path, ": corrupt or truncated OpenEXR file (" + printable(e.what()) + ")");
  } catch (...) {
    input_error(path, ": corrupt or truncated OpenEXR file");
  }
}

// Conventional order first, so messages read "channels: R, G, B, A" rather than OpenEXR's alphabetical order.
std::vector<std::string> channel_names(const Imf::ChannelList& list) {
  std::vector<std::string> names;
  for (const char* known : {"R", "G", "B", "A", "Z"})
    if (list.findChannel(known)) names.push_back(known);
  for (auto it = list.begin(); it != list.end(); ++it) {
    std::string n = it.name();
    if (n != "R" && n != "G" && n != "B" && n != "A" && n != "Z") names.push_back(n);
  }
  return names;
}

std::string join(const std::vector<std::string>& v) {
  if (v.empty()) return "none";
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + printable(s);
  return out;
}

Extent checked_size(const std::string& path, const Imath::Box2i& dw) {
  int64_t w = int64_t(dw.max.x) - dw.min.x + 1;
  int64_t h = int64_t(dw.max.y) - dw.min.y + 1;
  if (w <= 0 || h <= 0) input_error(path, ": empty data window");
  if (w > kMaxSide || h > kMaxSide || w * h > kMaxPixels)
    input_error(path, ": image too large (" + std::to_string(w) + "x" + std::to_string(h) + ")");
  return {uint32_t(w), uint32_t(h)};
}

// Opens the file and checks that it has the wanted channels at full resolution and all of its pixels.
std::unique_ptr<Imf::InputFile> open_for_pixels(const std::string& path, const std::vector<std::string>& wanted,
                                                Extent& size) {
  auto file = std::make_unique<Imf::InputFile>(path.c_str());
  const Imf::Header& header = file->header();
  size = checked_size(path, header.dataWindow());
  const Imf::ChannelList& list = header.channels();
  std::vector<std::string> missing;
  for (const std::string& name : wanted)
    if (!list.findChannel(name)) missing.push_back(name);
  if (!missing.empty())
    input_error(path, " has no " + join(missing) + (missing.size() == 1 ? " channel" : " channels") +
                          " (channels: " + join(channel_names(list)) + ")");
  for (const std::string& name : wanted) {
    const Imf::Channel& ch = *list.findChannel(name);
    // Reading a subsampled channel into a full-resolution slice would scatter it; nothing here writes such files.
    if (ch.xSampling != 1 || ch.ySampling != 1)
      input_error(path, ": channel " + printable(name) + " is subsampled (" + std::to_string(ch.xSampling) + "x" +
                            std::to_string(ch.ySampling) + "), which is not supported");
  }
  // A truncated file can still parse; without this check the missing rows would silently read as zero.
  if (!file->isComplete()) input_error(path, ": truncated OpenEXR file (some pixel data is missing)");
  return file;
}

// Reads the named channels into consecutive channels of img; `fill` is used for channels the file lacks.
ImageF read_channels(const std::string& path, const std::vector<std::string>& required,
                     const std::vector<std::pair<std::string, float>>& optional) {
  Extent size;
  auto file = open_for_pixels(path, required, size);
  const Imath::Box2i dw = file->header().dataWindow();
  const int channels = int(required.size() + optional.size());
  ImageF img = ImageF::filled(size.width, size.height, channels);
  const size_t xstride = sizeof(float) * size_t(channels);
  const size_t ystride = xstride * size.width;
  Imf::FrameBuffer fb;
  int c = 0;
  auto add = [&](const std::string& name, float fill) {
    // Slice::Make offsets the base pointer by the data window origin, so row dw.min.y lands in row 0 of img.
    fb.insert(name, Imf::Slice::Make(Imf::FLOAT, &img.data[size_t(c)], dw, xstride, ystride, 1, 1, fill));
    ++c;
  };
  for (const std::string& name : required) add(name, 0.0f);
  for (const auto& [name, fill] : optional) add(name, fill);  // absent in the file: OpenEXR writes fill
  file->setFrameBuffer(fb);
  file->readPixels(dw.min.y, dw.max.y);
  return img;
}

}  // namespace

ExrInfo read_exr_info(const std::string& path) {
  check_input_file(path);
  return guarded_read(path, [&] {
    Imf::InputFile file(path.c_str());
    return ExrInfo{checked_size(path, file.header().dataWindow()), channel_names(file.header().channels())};
  });
}

ImageF read_exr_rgba(const std::string& path) {
  check_input_file(path);
  return guarded_read(path, [&] { return read_channels(path, {"R", "G", "B"}, {{"A", 1.0f}}); });
}

ImageF read_exr_depth(const std::string& path) {
  check_input_file(path);
  return guarded_read(path, [&] { return read_channels(path, {"Z"}, {}); });
}

std::string encode_exr(const std::string& path, const ImageF& img) {
  if (!img.consistent()) throw std::logic_error("write_exr: image data does not match its size and channels");
  if (img.width == 0 || img.height == 0)
    throw RuntimeFailure("cannot write '" + path + "': the image is empty (" + extent_string(img.extent()) + ")");
  if (img.width > kMaxSide || img.height > kMaxSide)
    throw RuntimeFailure("cannot write '" + path + "': image too large (" + extent_string(img.extent()) + ")");

  // Encode in memory, then write the bytes ourselves: OutputFile writes its line offset table in its destructor
  // and swallows any failure there, so writing to disk through it could report success for a broken file.
  std::string bytes;
  try {
    const int w = int(img.width), h = int(img.height);
    Imf::Header header(w, h);
    header.compression() = Imf::ZIP_COMPRESSION;  // lossless and read by every EXR viewer
    header.lineOrder() = Imf::INCREASING_Y;       // top row first, like ImageF
    Imf::FrameBuffer fb;
    std::vector<half> halves;
    if (img.channels == 4) {
      halves.resize(img.data.size());
      for (size_t i = 0; i < img.data.size(); ++i) halves[i] = half(img.data[i]);  // round to nearest even
      const size_t xstride = 4 * sizeof(half);
      const char* names[4] = {"R", "G", "B", "A"};
      for (int c = 0; c < 4; ++c) {
        header.channels().insert(names[c], Imf::Channel(Imf::HALF));
        fb.insert(names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(&halves[size_t(c)]), xstride,
                                       xstride * img.width));
      }
    } else {
      header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
      // OpenEXR only reads through this pointer when writing; the Slice type just is not const-correct.
      char* base = reinterpret_cast<char*>(const_cast<float*>(img.data.data()));
      fb.insert("Z", Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * img.width));
    }
    Imf::StdOSStream stream;
    {
      Imf::OutputFile out(stream, header);
      out.setFrameBuffer(fb);
      out.writePixels(h);
    }  // the destructor writes the line offset table
    bytes = stream.str();
  } catch (const std::bad_alloc&) {
    throw RuntimeFailure("cannot write '" + path + "': out of memory");
  } catch (const std::exception& e) {
    throw RuntimeFailure("cannot write '" + path + "': " + e.what());
  }
  return bytes;
}

void write_exr(const std::string& path, const ImageF& img) { write_bytes_atomically(path, encode_exr(path, img)); }

}  // namespace vrg::io
