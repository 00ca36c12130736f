#include "fake_hidapi.hpp"

#include <hidapi.h>

#include <chrono>
#include <cstring>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

using vrg::test::fake_hid::Device;
using vrg::test::fake_hid::Read;

struct hid_device_ {
  std::string path;
  std::wstring error;
};

namespace {

struct State {
  std::mutex mutex;
  std::map<std::string, Device> devices;
  std::map<std::string, std::deque<Read>> reads;
  std::map<std::string, std::vector<std::vector<uint8_t>>> sent;
  std::map<std::string, int> handles;
  std::wstring global_error;
};

State& state() {
  static State s;
  return s;
}

std::wstring widen(const std::string& s) { return std::wstring(s.begin(), s.end()); }

wchar_t* wide_copy(const std::string& s) {
  const std::wstring w = widen(s);
  wchar_t* out = new wchar_t[w.size() + 1];
  std::wmemcpy(out, w.c_str(), w.size() + 1);
  return out;
}

}  // namespace

namespace vrg::test::fake_hid {

void reset() {
  State& s = state();
  std::lock_guard lock(s.mutex);
  s.devices.clear();
  s.reads.clear();
  s.sent.clear();
  s.handles.clear();
  s.global_error.clear();
}

void add_device(const Device& device) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  s.devices[device.path] = device;
}

void push_reads(const std::string& path, const std::vector<Read>& reads) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  for (const Read& r : reads) s.reads[path].push_back(r);
}

void unplug(const std::string& path) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  s.devices.erase(path);
  s.reads.erase(path);
}

std::vector<std::vector<uint8_t>> sent_feature_reports(const std::string& path) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  return s.sent[path];
}

int open_handles(const std::string& path) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  return s.handles[path];
}

int reads_left(const std::string& path) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  return int(s.reads[path].size());
}

}  // namespace vrg::test::fake_hid

extern "C" {

int hid_init(void) { return 0; }
int hid_exit(void) { return 0; }

struct hid_device_info* hid_enumerate(unsigned short vendor_id, unsigned short product_id) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  hid_device_info* head = nullptr;
  hid_device_info** tail = &head;
  for (const auto& [path, d] : s.devices) {
    if ((vendor_id && d.vendor_id != vendor_id) || (product_id && d.product_id != product_id)) continue;
    auto* info = new hid_device_info{};
    info->path = new char[path.size() + 1];
    std::memcpy(info->path, path.c_str(), path.size() + 1);
    info->vendor_id = d.vendor_id;
    info->product_id = d.product_id;
    info->serial_number = wide_copy("");
    info->manufacturer_string = wide_copy("Oculus VR, Inc.");
    info->product_string = wide_copy(d.product);
    info->interface_number = d.interface_number;
    *tail = info;
    tail = &info->next;
  }
  return head;
}

void hid_free_enumeration(struct hid_device_info* devs) {
  while (devs) {
    hid_device_info* next = devs->next;
    delete[] devs->path;
    delete[] devs->serial_number;
    delete[] devs->manufacturer_string;
    delete[] devs->product_string;
    delete devs;
    devs = next;
  }
}

hid_device* hid_open_path(const char* path) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  const auto it = s.devices.find(path);
  if (it == s.devices.end()) {
    s.global_error = L"No such file or directory";
    return nullptr;
  }
  if (!it->second.open_error.empty()) {
    s.global_error = it->second.open_error == vrg::test::fake_hid::kFailWithoutReason ? L"" : widen(it->second.open_error);
    return nullptr;
  }
  ++s.handles[path];
  return new hid_device_{path, L"Success"};
}

void hid_close(hid_device* dev) {
  if (!dev) return;
  State& s = state();
  {
    std::lock_guard lock(s.mutex);
    --s.handles[dev->path];
  }
  delete dev;
}

int hid_read_timeout(hid_device* dev, unsigned char* data, size_t length, int milliseconds) {
  State& s = state();
  std::unique_lock lock(s.mutex);
  if (!s.devices.count(dev->path)) {
    dev->error = L"No such device";
    return -1;
  }
  std::deque<Read>& q = s.reads[dev->path];
  if (q.empty()) {
    lock.unlock();
    // Idle: wait a little of the timeout, so a test's reader does not spin.
    std::this_thread::sleep_for(std::chrono::milliseconds(std::min(std::max(milliseconds, 0), 2)));
    return 0;
  }
  const Read r = q.front();
  q.pop_front();
  switch (r.kind) {
    case Read::Kind::timeout: return 0;
    case Read::Kind::error: dev->error = L"No such device"; return -1;
    case Read::Kind::report: break;
  }
  const size_t n = std::min(length, r.bytes.size());
  std::memcpy(data, r.bytes.data(), n);
  return int(n);
}

int hid_read(hid_device* dev, unsigned char* data, size_t length) { return hid_read_timeout(dev, data, length, -1); }

int hid_get_feature_report(hid_device* dev, unsigned char* data, size_t length) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  const auto it = s.devices.find(dev->path);
  if (it == s.devices.end()) return -1;
  const auto f = it->second.feature_reports.find(data[0]);
  if (f == it->second.feature_reports.end()) {
    dev->error = L"Broken pipe";
    return -1;
  }
  const size_t n = std::min(length, f->second.size());
  std::memcpy(data, f->second.data(), n);
  return int(n);
}

int hid_send_feature_report(hid_device* dev, const unsigned char* data, size_t length) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  const auto it = s.devices.find(dev->path);
  if (it == s.devices.end() || it->second.fail_sends) {
    dev->error = L"Broken pipe";
    return -1;
  }
  s.sent[dev->path].emplace_back(data, data + length);
  return int(length);
}

const wchar_t* hid_error(hid_device* dev) {
  if (dev) return dev->error.c_str();
  return state().global_error.c_str();
}

}  // extern "C"
