// engine/io: EXR and PNG files, and atomic output (docs/design.md, command-line contract).
#include <catch2/catch.hpp>

#include <span>

#include <sys/stat.h>
#include <unistd.h>

#include <ImfChannelList.h>
#include <ImfDeepFrameBuffer.h>
#include <ImfDeepScanLineOutputFile.h>
#include <ImfPartType.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <half.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb/stb_image.h>

#include "../support/temp_dir.hpp"
#include "core/diagnostics.hpp"
#include "io/atomic_file.hpp"
#include "io/exr.hpp"
#include "io/image.hpp"
#include "io/image_error.hpp"
#include "io/pixels.hpp"
#include "io/png.hpp"

namespace fs = std::filesystem;
using vrg::InputError;
using vrg::RuntimeFailure;
using vrg::io::ImageF;
using vrg::test::read_text;
using vrg::test::TempDir;

namespace {

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// An EXR with the given float channels over data window `dw`, for layouts write_exr never produces. Channel c of
// pixel (x, y) of the window is value(c, x, y).
template <class F>
void write_raw_exr(const std::string& path, const Imath::Box2i& display, const Imath::Box2i& dw,
                   const std::vector<std::string>& names, Imf::PixelType type, F value) {
  Imf::Header header(display, dw);
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<std::vector<float>> floats(names.size(), std::vector<float>(size_t(w * h)));
  std::vector<std::vector<half>> halves(names.size(), std::vector<half>(size_t(w * h)));
  Imf::FrameBuffer fb;
  for (size_t c = 0; c < names.size(); ++c) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        floats[c][size_t(y * w + x)] = value(int(c), x, y);
        halves[c][size_t(y * w + x)] = half(value(int(c), x, y));
      }
    header.channels().insert(names[c], Imf::Channel(type));
    const void* base = type == Imf::HALF ? static_cast<const void*>(halves[c].data()) : floats[c].data();
    const size_t size = type == Imf::HALF ? sizeof(half) : sizeof(float);
    fb.insert(names[c], Imf::Slice::Make(type, base, dw, size, size * size_t(w)));
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(fb);
  out.writePixels(h);
}

template <class F>
void expect_input_error(F f, const std::string& expected_substring) {
  try {
    f();
    FAIL("no InputError thrown");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains(expected_substring));
  }
}

struct Png {
  int w = 0, h = 0, comp = 0;
  std::vector<uint8_t> px;
};

Png read_png(const std::string& path) {
  Png p;
  unsigned char* data = stbi_load(path.c_str(), &p.w, &p.h, &p.comp, 0);
  REQUIRE(data != nullptr);
  p.px.assign(data, data + size_t(p.w * p.h * p.comp));
  stbi_image_free(data);
  return p;
}

}  // namespace

TEST_CASE("ImageF indexes interleaved channels row-major top row first", "[io]") {
  ImageF img = ImageF::filled(3, 2, 4);
  img.at(2, 1, 3) = 7.0f;
  CHECK(img.data.size() == 24);
  CHECK(img.data[(1 * 3 + 2) * 4 + 3] == 7.0f);
  CHECK(img.extent() == vrg::Extent{3, 2});
  CHECK(img.consistent());
  img.data.pop_back();
  CHECK_FALSE(img.consistent());
}

TEST_CASE("nonfinite_count counts NaN and both infinities nothing else", "[io]") {
  ImageF img = ImageF::filled(2, 2, 4, 1.0f);
  img.data[0] = std::numeric_limits<float>::quiet_NaN();
  img.data[5] = std::numeric_limits<float>::infinity();
  img.data[9] = -std::numeric_limits<float>::infinity();
  img.data[10] = std::numeric_limits<float>::max();
  img.data[11] = std::numeric_limits<float>::denorm_min();
  CHECK(img.nonfinite_count() == 3);
}

TEST_CASE("EXR round trip keeps half-representable RGBA values bit-identical", "[io][exr]") {
  TempDir dir;
  // Zero, negative zero, smallest subnormal and normal, largest finite, and values with all 11 significant bits.
  const float values[] = {0.0f, -0.0f, 1.0f, 0.5f, -2.0f, 65504.0f, 0x1p-24f, 0x1p-14f, 1.0009765625f,
                          0.333251953125f, -1234.0f, 3.0f};
  // 7x5, not square, so a swapped stride would show.
  ImageF img = ImageF::filled(7, 5, 4);
  for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = values[i % std::size(values)];
  img.at(6, 4, 0) = 42.0f;  // the last pixel, to catch an off-by-one row
  const std::string path = dir.file("rgba.exr");
  vrg::io::write_exr(path, img);

  const vrg::io::ExrInfo info = vrg::io::read_exr_info(path);
  CHECK(info.size == vrg::Extent{7, 5});
  CHECK(info.channels == std::vector<std::string>{"R", "G", "B", "A"});

  const ImageF back = vrg::io::read_exr_rgba(path);
  REQUIRE(back.width == 7);
  REQUIRE(back.height == 5);
  REQUIRE(back.channels == 4);
  REQUIRE(back.data.size() == img.data.size());
  size_t differing = 0;
  for (size_t i = 0; i < img.data.size(); ++i) differing += bits(back.data[i]) != bits(img.data[i]);
  CHECK(differing == 0);
  CHECK(back.at(6, 4, 0) == 42.0f);
}

TEST_CASE("EXR round trip of random RGBA is within half rounding (2^-11 relative)", "[io][exr]") {
  TempDir dir;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> mag(-10.0f, 10.0f);  // exponent: 2^-10 .. 2^10, all normal in half
  std::bernoulli_distribution negative(0.5);
  ImageF img = ImageF::filled(64, 33, 4);
  for (float& v : img.data) v = std::exp2(mag(rng)) * (negative(rng) ? -1.0f : 1.0f);
  const std::string path = dir.file("random.exr");
  vrg::io::write_exr(path, img);
  const ImageF back = vrg::io::read_exr_rgba(path);
  REQUIRE(back.data.size() == img.data.size());
  double worst = 0.0;
  for (size_t i = 0; i < img.data.size(); ++i)
    worst = std::max(worst, std::abs(double(back.data[i]) - img.data[i]) / std::abs(double(img.data[i])));
  CHECK(worst <= std::exp2(-11.0));
  CHECK(worst > 0.0);  // it really went through half
}

TEST_CASE("EXR round trip keeps NaN and infinities of RGBA", "[io][exr]") {
  TempDir dir;
  ImageF img = ImageF::filled(2, 1, 4, 0.25f);
  img.data[0] = std::numeric_limits<float>::quiet_NaN();
  img.data[1] = std::numeric_limits<float>::infinity();
  img.data[2] = -std::numeric_limits<float>::infinity();
  img.data[3] = 1e6f;  // beyond half's range: becomes +Inf
  vrg::io::write_exr(dir.file("nf.exr"), img);
  const ImageF back = vrg::io::read_exr_rgba(dir.file("nf.exr"));
  CHECK(back.nonfinite_count() == 4);
  CHECK(std::isnan(back.data[0]));
  CHECK(back.data[1] == std::numeric_limits<float>::infinity());
  CHECK(back.data[2] == -std::numeric_limits<float>::infinity());
  CHECK(back.data[3] == std::numeric_limits<float>::infinity());
  CHECK(back.data[4] == 0.25f);
}

TEST_CASE("EXR depth round trip through float Z is bit-exact", "[io][exr]") {
  TempDir dir;
  const float values[] = {1e9f, 1e-3f, 0.0f, 1.0f, 0.1f, 123.456f, std::numeric_limits<float>::denorm_min(),
                          std::numeric_limits<float>::max(), std::numeric_limits<float>::infinity()};
  ImageF img = ImageF::filled(9, 2, 1);
  for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = values[i % 9] * (i >= 9 ? 0.5f : 1.0f);
  const std::string path = dir.file("depth.exr");
  vrg::io::write_exr(path, img);

  const vrg::io::ExrInfo info = vrg::io::read_exr_info(path);
  CHECK(info.channels == std::vector<std::string>{"Z"});
  CHECK(info.size == vrg::Extent{9, 2});

  const ImageF back = vrg::io::read_exr_depth(path);
  REQUIRE(back.channels == 1);
  REQUIRE(back.data.size() == 18);
  size_t differing = 0;
  for (size_t i = 0; i < img.data.size(); ++i) differing += bits(back.data[i]) != bits(img.data[i]);
  CHECK(differing == 0);
  CHECK(back.at(0, 0, 0) == 1e9f);
  CHECK(back.at(1, 0, 0) == 1e-3f);
  CHECK(back.nonfinite_count() == 2);
}

TEST_CASE("EXR reader uses the data window with its min as the origin", "[io][exr]") {
  TempDir dir;
  const std::string path = dir.file("window.exr");
  // A 4x3 data window at (10, 20) inside a 100x100 display window; values encode their window coordinates.
  write_raw_exr(path, Imath::Box2i({0, 0}, {99, 99}), Imath::Box2i({10, 20}, {13, 22}), {"R", "G", "B", "A"},
                Imf::FLOAT, [](int c, int x, int y) { return float(c * 100 + y * 10 + x); });
  CHECK(vrg::io::read_exr_info(path).size == vrg::Extent{4, 3});
  const ImageF img = vrg::io::read_exr_rgba(path);
  REQUIRE(img.extent() == vrg::Extent{4, 3});
  CHECK(img.at(0, 0, 0) == 0.0f);
  CHECK(img.at(3, 0, 0) == 3.0f);
  CHECK(img.at(0, 2, 1) == 120.0f);
  CHECK(img.at(3, 2, 3) == 323.0f);
}

TEST_CASE("read_exr_rgba reads a file without alpha as alpha 1", "[io][exr]") {
  TempDir dir;
  const std::string path = dir.file("rgb.exr");
  write_raw_exr(path, Imath::Box2i({0, 0}, {2, 1}), Imath::Box2i({0, 0}, {2, 1}), {"R", "G", "B"}, Imf::HALF,
                [](int c, int x, int y) { return 0.25f * float(c + x + y); });
  const ImageF img = vrg::io::read_exr_rgba(path);
  REQUIRE(img.extent() == vrg::Extent{3, 2});
  CHECK(img.at(2, 1, 0) == 0.75f);  // 0.25 * (0 + 2 + 1)
  CHECK(img.at(2, 1, 2) == 1.25f);  // 0.25 * (2 + 2 + 1)
  size_t alpha_one = 0;
  for (uint32_t y = 0; y < 2; ++y)
    for (uint32_t x = 0; x < 3; ++x) alpha_one += img.at(x, y, 3) == 1.0f;
  CHECK(alpha_one == 6);
}

TEST_CASE("read_exr_depth reads a half Z channel", "[io][exr]") {
  TempDir dir;
  const std::string path = dir.file("halfz.exr");
  write_raw_exr(path, Imath::Box2i({0, 0}, {1, 0}), Imath::Box2i({0, 0}, {1, 0}), {"Z"}, Imf::HALF,
                [](int, int x, int) { return x == 0 ? 0.5f : 2048.0f; });
  const ImageF img = vrg::io::read_exr_depth(path);
  REQUIRE(img.data.size() == 2);
  CHECK(img.data[0] == 0.5f);
  CHECK(img.data[1] == 2048.0f);
}

TEST_CASE("a missing input file is an InputError naming it", "[io][exr][errors]") {
  TempDir dir;
  const std::string path = dir.file("nope.exr");
  expect_input_error([&] { vrg::io::read_exr_rgba(path); }, "input '" + path + "': file not found");
  expect_input_error([&] { vrg::io::read_exr_depth(path); }, "input '" + path + "': file not found");
  expect_input_error([&] { vrg::io::read_exr_info(path); }, "input '" + path + "': file not found");
}

TEST_CASE("a folder or FIFO given as input is an InputError naming it", "[io][exr][errors]") {
  TempDir dir;
  expect_input_error([&] { vrg::io::read_exr_rgba(dir.path.string()); },
                     "input '" + dir.path.string() + "': is a folder, not a file");
  // A FIFO would block a plain read forever.
  const std::string fifo = dir.file("pipe.exr");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  expect_input_error([&] { vrg::io::read_exr_depth(fifo); }, "input '" + fifo + "': not a regular file");
}

TEST_CASE("a file that is not OpenEXR is an InputError naming it", "[io][exr][errors]") {
  TempDir dir;
  const std::string text = dir.file("notes.exr");
  write_text(text, "hello, this is text\n");
  expect_input_error([&] { vrg::io::read_exr_rgba(text); }, "input '" + text + "': not an OpenEXR file (");
  const std::string empty = dir.file("empty.exr");
  write_text(empty, "");
  expect_input_error([&] { vrg::io::read_exr_info(empty); },
                     "input '" + empty + "': not an OpenEXR file (the file is empty)");
  // A PNG renamed to .exr: a plausible user mistake.
  const std::string png = dir.file("image.exr");
  vrg::io::write_png(png, ImageF::filled(1, 1, 4, 0.5f));
  expect_input_error([&] { vrg::io::read_exr_depth(png); }, "input '" + png + "': not an OpenEXR file (");
}

TEST_CASE("a truncated EXR file is an InputError naming it", "[io][exr][errors]") {
  TempDir dir;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  ImageF img = ImageF::filled(128, 64, 4);
  for (float& v : img.data) v = u(rng);
  const std::string good = dir.file("good.exr");
  vrg::io::write_exr(good, img);
  const std::string bytes = read_text(good);
  REQUIRE(bytes.size() > 1000);
  auto cut_to = [&](size_t keep) {
    const std::string cut = dir.file("cut" + std::to_string(keep) + ".exr");
    write_text(cut, bytes.substr(0, keep));
    return cut;
  };
  // The magic number, but not the whole version field.
  const std::string tiny = cut_to(6);
  expect_input_error([&] { vrg::io::read_exr_rgba(tiny); },
                     "input '" + tiny + "': not a readable OpenEXR file (truncated header");
  // Inside the header, inside the line offset table, in the pixel data, and the last byte only.
  for (size_t keep : {size_t(40), size_t(400), bytes.size() / 2, bytes.size() - 1}) {
    INFO("kept " << keep << " of " << bytes.size() << " bytes");
    const std::string cut = cut_to(keep);
    expect_input_error([&] { vrg::io::read_exr_rgba(cut); },
                       "input '" + cut + "': corrupt or truncated OpenEXR file (");
  }
}

TEST_CASE("a deep EXR is an InputError naming it", "[io][exr][errors]") {
  TempDir dir;
  const std::string path = dir.file("deep.exr");
  {
    Imf::Header header(1, 1);
    header.setType(Imf::DEEPSCANLINE);
    header.compression() = Imf::ZIPS_COMPRESSION;
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    Imf::DeepScanLineOutputFile out(path.c_str(), header);
    unsigned int count = 1;
    float z = 1.0f;
    float* zp = &z;
    Imf::DeepFrameBuffer fb;
    fb.insertSampleCountSlice(Imf::Slice(Imf::UINT, reinterpret_cast<char*>(&count), 0, 0));
    fb.insert("Z", Imf::DeepSlice(Imf::FLOAT, reinterpret_cast<char*>(&zp), 0, 0, sizeof(float)));
    out.setFrameBuffer(fb);
    out.writePixels(1);
  }
  expect_input_error([&] { vrg::io::read_exr_depth(path); },
                     "input '" + path + "': deep OpenEXR images are not supported");
}

TEST_CASE("an EXR claiming an absurd size is an InputError before any allocation", "[io][exr][errors]") {
  TempDir dir;
  const std::string path = dir.file("huge.exr");
  vrg::io::write_exr(path, ImageF::filled(1, 1, 4));
  std::string bytes = read_text(path);
  // Patch the data window attribute: name, type name, 4-byte size, then int32 min.x, min.y, max.x, max.y.
  const std::string attr("dataWindow\0box2i\0", 17);
  const size_t at = bytes.find(attr);
  REQUIRE(at != std::string::npos);
  const int32_t box[4] = {0, 0, 39999, 39999};
  std::memcpy(&bytes[at + attr.size() + 4], box, sizeof box);
  // Room for the line offset table such a header implies (40000 rows / 16 per ZIP block, 8 bytes each), so the file
  // is only lying about its size, not also truncated.
  bytes.append(40000 / 16 * 8, '\0');
  write_text(path, bytes);
  expect_input_error([&] { vrg::io::read_exr_info(path); }, "input '" + path + "': image too large (40000x40000)");
  expect_input_error([&] { vrg::io::read_exr_rgba(path); }, "input '" + path + "': image too large (40000x40000)");
  // One side past what a graph can hold (16384) is refused before its pixels are read, however few the pixels.
  const int32_t wide[4] = {0, 0, 16384, 0};
  std::memcpy(&bytes[at + attr.size() + 4], wide, sizeof wide);
  write_text(path, bytes);
  expect_input_error([&] { vrg::io::read_exr_info(path); }, "input '" + path + "': image too large (16385x1)");
}

TEST_CASE("a subsampled channel is an InputError naming it", "[io][exr][errors]") {
  TempDir dir;
  const std::string path = dir.file("sub.exr");
  {
    Imf::Header header(2, 2);
    std::vector<half> full(4, half(1.0f)), sub(1, half(1.0f));  // 2x2 samples, and 1 sample for 2x2 subsampling
    Imf::FrameBuffer fb;
    for (const char* name : {"R", "G", "B"}) {
      const bool subsampled = std::string(name) == "B";
      const int sampling = subsampled ? 2 : 1;
      header.channels().insert(name, Imf::Channel(Imf::HALF, sampling, sampling));
      char* base = reinterpret_cast<char*>(subsampled ? sub.data() : full.data());
      fb.insert(name, Imf::Slice(Imf::HALF, base, sizeof(half), sizeof(half) * size_t(2 / sampling), sampling,
                                 sampling));
    }
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(2);
  }
  expect_input_error([&] { vrg::io::read_exr_rgba(path); },
                     "input '" + path + "': channel B is subsampled (2x2), which is not supported");
}

TEST_CASE("an EXR without the wanted channels is an InputError listing the channels it has", "[io][exr][errors]") {
  TempDir dir;
  const std::string rgba = dir.file("color.exr");
  vrg::io::write_exr(rgba, ImageF::filled(2, 2, 4, 1.0f));
  expect_input_error([&] { vrg::io::read_exr_depth(rgba); },
                     "input '" + rgba + "' has no Z channel (channels: R, G, B, A)");
  const std::string depth = dir.file("depth.exr");
  vrg::io::write_exr(depth, ImageF::filled(2, 2, 1, 1.0f));
  expect_input_error([&] { vrg::io::read_exr_rgba(depth); },
                     "input '" + depth + "' has no R, G, B channels (channels: Z)");
  const std::string rb = dir.file("rb.exr");
  write_raw_exr(rb, Imath::Box2i({0, 0}, {0, 0}), Imath::Box2i({0, 0}, {0, 0}), {"R", "B", "alpha.mask"},
                Imf::HALF, [](int, int, int) { return 1.0f; });
  expect_input_error([&] { vrg::io::read_exr_rgba(rb); },
                     "input '" + rb + "' has no G channel (channels: R, B, alpha.mask)");
  // Control characters from a file never reach the terminal raw.
  const std::string esc = dir.file("esc.exr");
  write_raw_exr(esc, Imath::Box2i({0, 0}, {0, 0}), Imath::Box2i({0, 0}, {0, 0}), {"R", "G", "\x1b[2J"}, Imf::HALF,
                [](int, int, int) { return 1.0f; });
  expect_input_error([&] { vrg::io::read_exr_rgba(esc); },
                     "input '" + esc + "' has no B channel (channels: R, G, \\x1b[2J)");
}

TEST_CASE("writing an empty image is a RuntimeFailure and writes nothing", "[io][errors]") {
  TempDir dir;
  ImageF empty;
  CHECK_THROWS_AS(vrg::io::write_exr(dir.file("e.exr"), empty), RuntimeFailure);
  CHECK_THROWS_AS(vrg::io::write_png(dir.file("e.png"), empty), RuntimeFailure);
  CHECK(dir.entries() == 0);
}

TEST_CASE("writing into a missing folder is a RuntimeFailure naming the folder leaving no file",
          "[io][atomic][errors]") {
  TempDir dir;
  const std::string folder = dir.file("missing");
  const std::string path = folder + "/out.exr";
  try {
    vrg::io::write_exr(path, ImageF::filled(1, 1, 4));
    FAIL("no RuntimeFailure thrown");
  } catch (const RuntimeFailure& e) {
    CHECK(std::string(e.what()) == "cannot write '" + path + "': folder '" + folder + "' does not exist");
  }
  CHECK_THROWS_AS(vrg::io::write_png(folder + "/out.png", ImageF::filled(1, 1, 4)), RuntimeFailure);
  CHECK_FALSE(fs::exists(folder));
  CHECK(dir.entries() == 0);
}

TEST_CASE("writing over a folder is a RuntimeFailure", "[io][atomic][errors]") {
  TempDir dir;
  fs::create_directory(dir.path / "taken");
  CHECK_THROWS_WITH(vrg::io::write_bytes_atomically(dir.file("taken"), "x"),
                    "cannot write '" + dir.file("taken") + "': it is a folder");
  CHECK(dir.entries() == 1);
}

TEST_CASE("write targets that are not a file in an existing folder are RuntimeFailures", "[io][atomic][errors]") {
  TempDir dir;
  write_text(dir.file("plain"), "x");
  const std::string under_file = dir.file("plain") + "/out.exr";
  CHECK_THROWS_WITH(vrg::io::write_bytes_atomically(under_file, "x"),
                    "cannot write '" + under_file + "': '" + dir.file("plain") + "' is not a folder");
  CHECK_THROWS_WITH(vrg::io::write_bytes_atomically("", "x"), "cannot write '': empty file name");
  CHECK_THROWS_WITH(vrg::io::write_bytes_atomically(dir.path.string() + "/", "x"),
                    "cannot write '" + dir.path.string() + "/': not a file name");
  // /proc takes no new files, even from root, so this reaches the failure of mkstemp.
  CHECK_THROWS_WITH(vrg::io::write_bytes_atomically("/proc/vrg_io_test.exr", "x"),
                    Catch::StartsWith("cannot write '/proc/vrg_io_test.exr': cannot create a temporary file in "
                                      "'/proc': "));
  CHECK(dir.entries() == 1);
}

TEST_CASE("a full disk is a RuntimeFailure naming the target and the OS reason", "[io][atomic][errors]") {
  // /dev/full fails every write with ENOSPC.
  CHECK_THROWS_WITH(vrg::io::write_bytes_to("/dev/full", "some bytes", "out/a.exr"),
                    "cannot write 'out/a.exr': " + std::string(std::strerror(ENOSPC)));
}

TEST_CASE("a failed write does not replace an existing good file and leaves no temporary file",
          "[io][atomic][errors]") {
  TempDir dir;
  const std::string path = dir.file("out.exr");
  write_text(path, "good");
  std::string seen_temp;
  CHECK_THROWS_WITH(vrg::io::write_file_atomically(path,
                                                   [&](const std::string& temp) {
                                                     seen_temp = temp;
                                                     write_text(temp, "half-written garbage");
                                                     throw RuntimeFailure("simulated failure");
                                                   }),
                    "simulated failure");
  CHECK(read_text(path) == "good");
  CHECK(dir.entries() == 1);
  // The temporary file was in the target's folder, hidden, and named after the target.
  CHECK(fs::path(seen_temp).parent_path() == dir.path);
  CHECK_THAT(fs::path(seen_temp).filename().string(), Catch::StartsWith(".out.exr.tmp-"));
  CHECK_FALSE(fs::exists(seen_temp));
}

TEST_CASE("an atomic write replaces the file keeps its mode and leaves only the target", "[io][atomic]") {
  TempDir dir;
  const std::string path = dir.file("a.txt");
  vrg::io::write_bytes_atomically(path, "first");
  const mode_t mask = ::umask(022);
  ::umask(mask);
  CHECK((fs::status(path).permissions() & fs::perms::all) == fs::perms(0666 & ~mask));
  CHECK(read_text(path) == "first");

  ::chmod(path.c_str(), 0640);
  vrg::io::write_bytes_atomically(path, "second, longer");
  CHECK(read_text(path) == "second, longer");
  CHECK((fs::status(path).permissions() & fs::perms::all) == fs::perms(0640));
  CHECK(dir.entries() == 1);
}

TEST_CASE("a long file name still gets a temporary file within NAME_MAX", "[io][atomic]") {
  TempDir dir;
  const std::string path = dir.file(std::string(250, 'n') + ".exr");
  vrg::io::write_exr(path, ImageF::filled(1, 1, 1, 3.0f));
  CHECK(vrg::io::read_exr_depth(path).data.at(0) == 3.0f);
}

TEST_CASE("linear_to_srgb8 follows the piecewise sRGB curve with round to nearest", "[io][png]") {
  CHECK(vrg::io::linear_to_srgb8(0.0f) == 0);
  CHECK(vrg::io::linear_to_srgb8(1.0f) == 255);
  CHECK(vrg::io::linear_to_srgb8(0.5f) == 188);        // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354 -> 187.5 -> 188
  CHECK(vrg::io::linear_to_srgb8(0.0031308f) == 10);   // 12.92 * 0.0031308 = 0.04045 -> 10.31 -> 10
  CHECK(vrg::io::linear_to_srgb8(0.18f) == 118);       // photographic mid gray: 0.4614 -> 117.7
  CHECK(vrg::io::linear_to_srgb8(0.001f) == 3);        // linear segment: 12.92e-3 * 255 = 3.29
  CHECK(vrg::io::linear_to_srgb8(-1.0f) == 0);
  CHECK(vrg::io::linear_to_srgb8(7.0f) == 255);
  CHECK(vrg::io::linear_to_srgb8(std::numeric_limits<float>::quiet_NaN()) == 0);
  CHECK(vrg::io::linear_to_srgb8(std::numeric_limits<float>::infinity()) == 255);
}

TEST_CASE("PNG preview stores sRGB-encoded color and linear alpha", "[io][png]") {
  TempDir dir;
  ImageF img = ImageF::filled(4, 2, 4);
  const float linear[4] = {0.0f, 1.0f, 0.5f, 0.0031308f};
  for (uint32_t x = 0; x < 4; ++x) {
    img.at(x, 0, 0) = img.at(x, 0, 1) = img.at(x, 0, 2) = linear[x];
    img.at(x, 0, 3) = 1.0f;
  }
  // Second row: clamping and alpha.
  img.at(0, 1, 0) = -0.5f;
  img.at(0, 1, 1) = 2.0f;
  img.at(0, 1, 2) = std::numeric_limits<float>::quiet_NaN();
  img.at(0, 1, 3) = 0.5f;
  img.at(1, 1, 3) = 0.2f;
  const std::string path = dir.file("color.png");
  vrg::io::write_png(path, img);

  const Png png = read_png(path);
  REQUIRE(png.w == 4);
  REQUIRE(png.h == 2);
  REQUIRE(png.comp == 4);
  auto px = [&](int x, int y, int c) { return int(png.px[size_t((y * 4 + x) * 4 + c)]); };
  const int expected[4] = {0, 255, 188, 10};
  for (int x = 0; x < 4; ++x) {
    INFO("x = " << x);
    CHECK(px(x, 0, 0) == expected[x]);
    CHECK(px(x, 0, 1) == expected[x]);
    CHECK(px(x, 0, 2) == expected[x]);
    CHECK(px(x, 0, 3) == 255);
  }
  CHECK(px(0, 1, 0) == 0);
  CHECK(px(0, 1, 1) == 255);
  CHECK(px(0, 1, 2) == 0);
  CHECK(px(0, 1, 3) == 128);  // 127.5 rounds up
  CHECK(px(1, 1, 3) == 51);   // 0.2 * 255, no sRGB curve
}

TEST_CASE("PNG depth preview maps finite min..max to 255..0 and non-finite to 0", "[io][png]") {
  TempDir dir;
  ImageF img = ImageF::filled(6, 1, 1);
  const float depth[6] = {2.0f, 4.0f, 3.0f, std::numeric_limits<float>::infinity(),
                          std::numeric_limits<float>::quiet_NaN(), 2.5f};
  for (uint32_t x = 0; x < 6; ++x) img.at(x, 0, 0) = depth[x];
  const std::string path = dir.file("depth.png");
  vrg::io::write_png(path, img);
  const Png png = read_png(path);
  REQUIRE(png.comp == 1);
  REQUIRE(png.px.size() == 6);
  CHECK(int(png.px[0]) == 255);  // nearest
  CHECK(int(png.px[1]) == 0);    // farthest
  CHECK(int(png.px[2]) == 128);  // halfway: 127.5 rounds up
  CHECK(int(png.px[3]) == 0);
  CHECK(int(png.px[4]) == 0);
  CHECK(int(png.px[5]) == 191);  // 0.75 * 255 = 191.25

  vrg::io::write_png(path, ImageF::filled(2, 1, 1, 5.0f));  // constant depth
  const Png flat = read_png(path);
  CHECK(int(flat.px[0]) == 255);
  CHECK(int(flat.px[1]) == 255);
}

TEST_CASE("image error compares color channels on values clamped to 0..1") {
  ImageF a = ImageF::filled(2, 1, 4, 0.0f), b = ImageF::filled(2, 1, 4, 0.0f);
  b.at(0, 0, 0) = 0.5f;  // one error of 0.5
  b.at(1, 0, 1) = 3.0f;  // clamped to 1: an error of 1
  b.at(1, 0, 3) = 1.0f;  // alpha: not compared
  const vrg::io::ImageError e = vrg::io::image_error(a, b);
  CHECK(e.values == 6);
  CHECK(e.max_abs == 1.0);
  CHECK(e.mean_abs == Approx(1.5 / 6));
  CHECK(e.psnr_db == Approx(10 * std::log10(6 / 1.25)));  // peak 1: 10·log10(n / Σe²)
  const auto first = vrg::io::image_error(a, b, [](uint32_t x, uint32_t) { return x == 0; });
  CHECK(first.values == 3);
  CHECK(first.max_abs == 0.5);
  CHECK(std::isinf(vrg::io::image_error(a, a).psnr_db));
  CHECK(std::isnan(vrg::io::image_error(a, b, [](uint32_t, uint32_t) { return false; }).mean_abs));
}

TEST_CASE("unpack_pixels reads texels in place and refuses a buffer shorter than the image", "[io]") {
  // Two rgba16f texels: 1.0 (0x3c00) and 0.5 (0x3800) in every channel, IEEE half.
  const std::vector<uint8_t> bytes{0x00, 0x3c, 0x00, 0x3c, 0x00, 0x3c, 0x00, 0x3c,
                                   0x00, 0x38, 0x00, 0x38, 0x00, 0x38, 0x00, 0x38};
  const ImageF img = vrg::io::unpack_pixels(bytes, vrg::Format::rgba16f, {2, 1});
  CHECK(img.at(0, 0, 0) == 1.0f);
  CHECK(img.at(1, 0, 3) == 0.5f);
  CHECK_THROWS_AS(vrg::io::unpack_pixels(std::span(bytes).first(15), vrg::Format::rgba16f, {2, 1}), std::logic_error);
}
