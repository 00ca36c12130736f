#include "tracking/recording.hpp"

#include <charconv>

#include "core/diagnostics.hpp"
#include "core/read_file.hpp"
#include "io/atomic_file.hpp"
#include "tracking/report_queue.hpp"
#include "tracking/rift_models.hpp"

namespace vrg::tracking {
namespace {

constexpr int kMaxErrors = 20;
constexpr const char* kHeaderForm = "'# vrgraph-hid 1 vid=VVVV pid=PPPP'";

struct Field {
  std::string_view text;
  int col = 0;  // 1-based
};

std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back({line.substr(start, i - start), int(start) + 1});
  }
  return out;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

class Parser {
 public:
  explicit Parser(const std::string& name) : name_(name) {}

  void error(int line, int col, std::string message) {
    if (diag_.error_count() < kMaxErrors) {
      diag_.error({name_, line, col}, std::move(message));
    } else if (!stopped_) {
      diag_.note({name_, line, 0}, "too many errors; the rest of the file is not checked");
      stopped_ = true;
    }
  }
  bool stopped() const { return stopped_; }

  void header(std::string_view line, Recording& rec) {
    const std::vector<Field> f = split_fields(line);
    if (f.size() < 2 || f[0].text != "#" || f[1].text != "vrgraph-hid") {
      error(1, 1, std::string("expected the header ") + kHeaderForm + " on the first line");
      return;
    }
    if (f.size() != 5) {
      error(1, 1, std::string("the header must read ") + kHeaderForm);
      return;
    }
    if (f[2].text != std::to_string(kRecordingVersion))
      error(1, f[2].col, "unsupported recording version '" + std::string(f[2].text) + "' (this build reads version " +
                             std::to_string(kRecordingVersion) + ")");
    id_field(f[3], "vid=", rec.vendor_id);
    id_field(f[4], "pid=", rec.product_id);
  }

  void report(std::string_view line, int line_no, Recording& rec) {
    const std::vector<Field> f = split_fields(line);
    if (f.size() != 2) {
      error(line_no, 1, "expected 'HOST_TIME_US HEX_BYTES', found " + std::to_string(f.size()) + " fields");
      return;
    }
    RecordedReport r;
    r.line = line_no;
    const auto [end, ec] = std::from_chars(f[0].text.data(), f[0].text.data() + f[0].text.size(), r.host_time_us);
    if (ec != std::errc() || end != f[0].text.data() + f[0].text.size() || r.host_time_us < 0) {
      error(line_no, f[0].col, "bad time '" + std::string(f[0].text) + "': expected microseconds, a whole number");
      return;
    }
    if (!hex_bytes(f[1], line_no, r.bytes)) return;
    if (!rec.reports.empty() && r.host_time_us < rec.reports.back().host_time_us) {
      error(line_no, f[0].col, "time " + std::to_string(r.host_time_us) + " us is earlier than the previous report's " +
                                   std::to_string(rec.reports.back().host_time_us) + " us");
      return;
    }
    if (!rec.reports.empty() && r.host_time_us - rec.reports.front().host_time_us > kMaxRecordingSpan_us) {
      error(line_no, f[0].col, "time " + std::to_string(r.host_time_us) + " us is more than a day after the first report's " +
                                   std::to_string(rec.reports.front().host_time_us) + " us: a recording spans a day at most");
      return;
    }
    rec.reports.push_back(std::move(r));
  }

  Diagnostics& diagnostics() { return diag_; }

 private:
  void id_field(const Field& f, std::string_view key, uint16_t& out) {
    if (f.text.substr(0, key.size()) != key || !parse_hex_id(f.text.substr(key.size()), out))
      error(1, f.col, "bad '" + std::string(f.text) + "': expected " + std::string(key) + " and 1 to 4 hex digits");
  }

  bool hex_bytes(const Field& f, int line_no, std::vector<uint8_t>& out) {
    if (f.text.size() % 2 != 0) {
      error(line_no, f.col, "odd number of hex digits (" + std::to_string(f.text.size()) + ") in the report bytes");
      return false;
    }
    if (f.text.size() / 2 > kMaxReportBytes) {
      error(line_no, f.col, "a report of " + std::to_string(f.text.size() / 2) + " bytes: more than the " +
                                std::to_string(kMaxReportBytes) + " a report can hold");
      return false;
    }
    out.resize(f.text.size() / 2);
    for (size_t i = 0; i < f.text.size(); i += 2) {
      const int hi = hex_value(f.text[i]), lo = hex_value(f.text[i + 1]);
      if (hi < 0 || lo < 0) {
        const size_t at = hi < 0 ? i : i + 1;
        error(line_no, f.col + int(at), "bad hex digit '" + std::string(1, f.text[at]) + "' in the report bytes");
        return false;
      }
      out[i / 2] = uint8_t(hi * 16 + lo);
    }
    return true;
  }

  std::string name_;
  Diagnostics diag_;
  bool stopped_ = false;
};

}  // namespace

double Recording::time_s(size_t report) const {
  return double(reports[report].host_time_us - reports.front().host_time_us) * 1e-6;
}

Recording parse_recording(std::string_view text, const std::string& name) {
  Recording rec;
  rec.path = name;
  Parser parser(name);
  int line_no = 0;
  size_t pos = 0;
  while (pos < text.size() && !parser.stopped()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      parser.header(line, rec);
    } else if (line.find_first_not_of(" \t") == std::string_view::npos || line.front() == '#') {
      if (!line.empty() && line.front() == '#') rec.comments.emplace_back(line.substr(line.size() > 1 && line[1] == ' ' ? 2 : 1));
    } else {
      parser.report(line, line_no, rec);
    }
  }
  if (line_no == 0) parser.error(0, 0, std::string("empty file: expected the header ") + kHeaderForm);
  if (!parser.diagnostics().has_errors() && rec.reports.empty())
    parser.error(0, 0, "no reports after the header");
  if (parser.diagnostics().has_errors()) throw InputError(parser.diagnostics());
  return rec;
}

Recording read_recording(const std::string& path) {
  // A regular file only (a FIFO or /dev/zero would be read forever), up to kMaxRecordingBytes.
  std::string why;
  const auto text = read_regular_file(path, kMaxRecordingBytes, why);
  if (!text) throw InputError("cannot read recording '" + path + "': " + why);
  return parse_recording(*text, path);
}

std::string format_recording(const Recording& rec) {
  static const char* digits = "0123456789abcdef";
  std::string out = "# vrgraph-hid " + std::to_string(kRecordingVersion) + " vid=" +
                    ids_string(rec.vendor_id, rec.product_id).replace(4, 1, " pid=") + "\n";
  for (const std::string& c : rec.comments) out += "# " + c + "\n";
  for (const RecordedReport& r : rec.reports) {
    out += std::to_string(r.host_time_us);
    out += ' ';
    for (uint8_t b : r.bytes) {
      out += digits[b >> 4];
      out += digits[b & 15];
    }
    out += '\n';
  }
  return out;
}

void write_recording(const std::string& path, const Recording& recording) {
  io::write_bytes_atomically(path, format_recording(recording));
}

}  // namespace vrg::tracking
