// Fuzzing the EXR reader (docs/reliability.md): files the writer makes and files OpenEXR writes in other layouts
// (every compression, tiles, offset data windows, other channels), mutated byte by byte and field by field, and
// random bytes behind the magic number. Whatever the file, read_exr_info, read_exr_rgba and read_exr_depth return a
// consistent image or throw vrg::InputError (exit status 2) with a printable message; nothing else leaves, and under
// the asan preset no memory error, leak or undefined behaviour. VRGRAPH_FUZZ_CASES sets the number of cases.
#include <catch2/catch.hpp>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>
#include <ImfTiledOutputFile.h>
#include <half.h>

#include <filesystem>
#include <fstream>

#include "../support/fuzz.hpp"
#include "core/diagnostics.hpp"
#include "io/exr.hpp"

using namespace vrg;
namespace fuzz = vrg::test::fuzz;

namespace {

// A small file in one of the layouts OpenEXR can write: `channels` of `type`, compressed, scanlines or tiles.
std::string exr_bytes(int w, int h, const std::vector<std::string>& channels, Imf::PixelType type,
                      Imf::Compression compression, bool tiled, int x0 = 0, int y0 = 0) {
  const Imath::Box2i window({x0, y0}, {x0 + w - 1, y0 + h - 1});
  Imf::Header header(window, window);
  header.compression() = compression;
  for (const std::string& c : channels) header.channels().insert(c, Imf::Channel(type));
  const size_t px = size_t(w) * size_t(h);
  std::vector<float> floats(px * channels.size());
  std::vector<half> halves(floats.size());
  for (size_t i = 0; i < floats.size(); ++i) halves[i] = half(floats[i] = float(i % 97) / 13.0f);
  const size_t bytes = type == Imf::FLOAT ? sizeof(float) : sizeof(half);
  char* base = type == Imf::FLOAT ? reinterpret_cast<char*>(floats.data()) : reinterpret_cast<char*>(halves.data());
  const size_t xs = bytes * channels.size(), ys = xs * size_t(w);
  // Slices are addressed by pixel coordinates: shift the base by the data window's origin.
  base -= ptrdiff_t(x0) * ptrdiff_t(xs) + ptrdiff_t(y0) * ptrdiff_t(ys);
  Imf::FrameBuffer fb;
  for (size_t c = 0; c < channels.size(); ++c) fb.insert(channels[c], Imf::Slice(type, base + c * bytes, xs, ys));
  Imf::StdOSStream out;
  if (tiled) {
    header.setTileDescription(Imf::TileDescription(4, 4, Imf::ONE_LEVEL));
    Imf::TiledOutputFile file(out, header);
    file.setFrameBuffer(fb);
    file.writeTiles(0, file.numXTiles() - 1, 0, file.numYTiles() - 1);
  } else {
    Imf::OutputFile file(out, header);
    file.setFrameBuffer(fb);
    file.writePixels(h);
  }
  return out.str();
}

std::vector<std::string> corpus() {
  using C = std::vector<std::string>;
  std::vector<std::string> files;
  for (Imf::Compression c : {Imf::NO_COMPRESSION, Imf::RLE_COMPRESSION, Imf::ZIPS_COMPRESSION, Imf::ZIP_COMPRESSION,
                             Imf::PIZ_COMPRESSION, Imf::PXR24_COMPRESSION, Imf::B44_COMPRESSION, Imf::DWAA_COMPRESSION})
    files.push_back(exr_bytes(13, 7, C{"R", "G", "B", "A"}, Imf::HALF, c, false));
  files.push_back(exr_bytes(9, 5, C{"Z"}, Imf::FLOAT, Imf::ZIP_COMPRESSION, false));
  files.push_back(exr_bytes(9, 5, C{"Z"}, Imf::HALF, Imf::NO_COMPRESSION, false, -3, 2));
  files.push_back(exr_bytes(10, 6, C{"R", "G", "B"}, Imf::FLOAT, Imf::PIZ_COMPRESSION, true));
  files.push_back(exr_bytes(1, 1, C{"Y", "ry"}, Imf::UINT, Imf::NO_COMPRESSION, false));
  files.push_back(exr_bytes(17, 3, C{"R", "G", "B", "A", "Z", "extra"}, Imf::HALF, Imf::RLE_COMPRESSION, true, 5, -4));
  io::ImageF img = io::ImageF::filled(6, 4, 4, 0.5f);
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("vrg_fuzz_seed_" + std::to_string(::getpid()) + ".exr");
  io::write_exr(p.string(), img);  // the writer's own layout
  std::ifstream in(p, std::ios::binary);
  files.emplace_back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(p);
  return files;
}

// Header fields are little-endian 32-bit integers (sizes, offsets, counts): set one to an extreme.
std::string mutate_field(std::string s, std::mt19937_64& rng) {
  static const int32_t values[] = {0, -1, 1, 0x7fffffff, int32_t(0x80000000), 16384, 65536, 1 << 28, -65536};
  if (s.size() < 8) return s;
  const size_t at = 4 + fuzz::below(rng, s.size() - 7);
  const int32_t v = values[fuzz::below(rng, std::size(values))];
  for (int k = 0; k < 4; ++k) s[at + size_t(k)] = char((uint32_t(v) >> (8 * k)) & 0xff);
  return s;
}

}  // namespace

TEST_CASE("fuzz: random and mutated EXR files read as images or give input errors and nothing else") {
  const std::vector<std::string> files = corpus();
  const std::string path = (std::filesystem::temp_directory_path() / ("vrg_fuzz_" + std::to_string(::getpid()) + ".exr")).string();
  const size_t first = fuzz::first_case(), count = fuzz::case_count(2000);
  size_t read = 0, refused = 0;
  for (size_t i = first; i < first + count; ++i) {
    std::mt19937_64 rng = fuzz::case_rng(15, i);
    const std::string& seed = files[fuzz::below(rng, files.size())];
    std::string bytes;
    switch (i % 4) {
      case 0: bytes = fuzz::mutate_bytes(seed, rng); break;
      case 1: bytes = mutate_field(seed, rng); break;
      case 2: bytes = fuzz::mutate_bytes(mutate_field(seed, rng), rng); break;
      case 3: bytes = seed.substr(0, 8) + fuzz::random_bytes(rng, fuzz::below(rng, 400)); break;  // magic, version
    }
    if (fuzz::show_cases()) std::fprintf(stderr, "case %zu: %zu bytes\n", i, bytes.size());
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    for (int reader = 0; reader < 3; ++reader) {
      try {
        if (reader == 0) {
          const io::ExrInfo info = io::read_exr_info(path);
          if (info.size.width == 0 || info.size.height == 0) FAIL("case " << i << ": an empty size");
        } else {
          const io::ImageF img = reader == 1 ? io::read_exr_rgba(path) : io::read_exr_depth(path);
          if (!img.consistent() || img.width == 0) FAIL("case " << i << ": an inconsistent image");
        }
        ++read;
      } catch (const InputError& e) {
        ++refused;
        if (!fuzz::printable_report(e.diagnostics().format())) FAIL("case " << i << ": a message with a raw control byte");
      } catch (const std::exception& e) {
        FAIL("case " << i << " (reader " << reader << ") threw " << e.what());
      }
    }
  }
  std::filesystem::remove(path);
  INFO(read << " reads, " << refused << " refused");
  CHECK(read + refused == 3 * count);
  CHECK((count < 100 || (read > 0 && refused > 0)));
}
