#include "display.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/diagnostics.hpp"
#include "frame_stats.hpp"
#include "gpu/check.hpp"
#include "gpu/context.hpp"
#include "gpu/swapchain.hpp"
#include "graph/context.hpp"
#include "graph/executor.hpp"
#include "graph/loader.hpp"
#include "graph_session.hpp"
#include "screenshot.hpp"
#include "tracking/clock.hpp"
#include "window.hpp"

namespace vrg::hmdview {
namespace {

using tool::GraphArgs;
using tool::GraphSession;

std::string default_graph() {
  for (const std::string& dir : graph::default_config_dirs()) {
    const std::string g = dir + "/graphs/headset_layered.yaml";
    if (std::filesystem::exists(g)) return g;
  }
  throw InputError("no configs/graphs/headset_layered.yaml found; give --graph FILE");
}

Extent parse_size(const std::string& text) {
  unsigned w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%u%c%u%c", &w, &x, &h, &extra) != 3 || x != 'x' || w == 0 || h == 0 || w > 16384 ||
      h > 16384)
    throw InputError("--window " + text + ": expected WIDTHxHEIGHT in pixels, for example 1280x720");
  return {w, h};
}

std::map<long long, std::string> parse_screenshots(const std::vector<std::string>& specs) {
  std::map<long long, std::string> out;
  for (const std::string& s : specs) {
    const auto [frame, file] = tool::split_binding(s, "--screenshot", "FRAME=FILE.png");
    long long n = -1;
    char extra = 0;
    if (std::sscanf(frame.c_str(), "%lld%c", &n, &extra) != 1 || n < 0)
      throw InputError("--screenshot " + s + ": FRAME must be a frame number from 0");
    if (file.size() < 4 || file.compare(file.size() - 4, 4, ".png") != 0)
      throw InputError("--screenshot " + s + ": the file must end in .png");
    out[n] = file;
  }
  return out;
}

// The graph as the user gave it, plus what the display needs: the shown output into the swapchain, timewarp on in
// every distort pass (unless --timewarp off).
GraphArgs graph_args(const HmdviewArgs& a, const graph::GraphDesc* desc, const std::string& output,
                     const gpu::Swapchain* swapchain) {
  GraphArgs g;
  g.graph = a.graph.empty() ? default_graph() : a.graph;
  g.sets = a.sets;
  g.profile = a.profile;
  // The user's own PASS.timewarp, if given, stands (a key may be set once).
  auto set_by_user = [&](const std::string& key) {
    return std::any_of(a.sets.begin(), a.sets.end(), [&](const std::string& s) { return s.rfind(key + "=", 0) == 0; });
  };
  if (desc && a.timewarp)
    for (const graph::PassDesc& p : desc->passes)
      if (p.type == "distort" && !set_by_user(p.name + ".timewarp")) g.sets.push_back(p.name + ".timewarp=true");
  if (swapchain) {
    graph::ImportDesc d;
    d.format = swapchain->format();
    d.usage = graph::import_color_attachment;
    if (swapchain->usage() & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) d.usage |= graph::import_transfer_src;
    d.rotating = true;
    d.leave = graph::Layout::present_src;
    g.imports[output] = d;
  }
  return g;
}

// The graph compiled for the swapchain and its executor; rebuilt when --watch sees the file change.
struct Shown {
  GraphSession session;
  std::unique_ptr<graph::Executor> executor;
};

// One frame slot per swapchain image, with frames_in_flight of them in flight at most: a swapchain hands its images
// out in turn, so each slot keeps drawing into one image and its recorded commands stay valid. With fewer slots than
// images every slot would meet another image each frame and be recorded again.
int frame_slots(const gpu::Swapchain& swapchain, int frames_in_flight) {
  return std::max(frames_in_flight, int(swapchain.images().size()));
}

std::unique_ptr<Shown> show(gpu::Context& ctx, const GraphArgs& args, const std::string& output,
                            const gpu::Swapchain& swapchain, int frames_in_flight) {
  auto s = std::make_unique<Shown>();
  s->session = tool::open_graph(args, false);
  for (const graph::PlannedResource& r : s->session.plan.resources)
    if (r.kind == graph::ResourceKind::input && r.first_step >= 0)
      throw InputError("the graph reads the input '" + r.name + "'; hmdview draws graphs that need no input files");
  graph::ExecutorOptions o;
  o.frames_in_flight = frame_slots(swapchain, frames_in_flight);
  s->executor = std::make_unique<graph::Executor>(ctx, s->session.plan, o);
  s->executor->set_frames_in_flight(frames_in_flight);
  s->executor->bind_import(output, {swapchain.images(), {swapchain.extent().width, swapchain.extent().height}});
  s->executor->upload_inputs({});
  return s;
}

struct SyncObjects {
  gpu::Context& ctx;
  std::vector<VkSemaphore> acquired;  // per frame slot
  std::vector<VkSemaphore> rendered;  // per swapchain image
  SyncObjects(gpu::Context& c, size_t slots, size_t images) : ctx(c) {
    grow(acquired, slots);
    grow(rendered, images);
  }
  ~SyncObjects() {
    vkDeviceWaitIdle(ctx.device());
    for (VkSemaphore s : acquired) vkDestroySemaphore(ctx.device(), s, nullptr);
    for (VkSemaphore s : rendered) vkDestroySemaphore(ctx.device(), s, nullptr);
  }
  void grow(std::vector<VkSemaphore>& v, size_t n) {
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    while (v.size() < n) {
      v.push_back(VK_NULL_HANDLE);
      VK_CHECK(vkCreateSemaphore(ctx.device(), &si, nullptr, &v.back()));
    }
  }
};

std::filesystem::file_time_type mtime(const std::string& path) {
  std::error_code ec;
  return std::filesystem::last_write_time(path, ec);
}

}  // namespace

int run_hmdview(const HmdviewArgs& a) {
  auto screenshots = parse_screenshots(a.screenshots);
  if (a.frames > 0 && !screenshots.empty() && screenshots.rbegin()->first >= a.frames)
    throw InputError("--screenshot " + std::to_string(screenshots.rbegin()->first) + "=" + screenshots.rbegin()->second +
                     ": the run has " + std::to_string(a.frames) + " frames (--frames), numbered from 0");
  if (a.fps != 0 && !a.head.as_fast_as_possible)
    throw InputError("--fps sets the frame clock of --as-fast-as-possible; without it frames follow the display");
  HeadInput::check(a.head);
  const auto mode = gpu::parse_present_mode(a.present);
  if (!mode) throw InputError("--present " + a.present + ": expected fifo, mailbox or immediate");
  // A first look at the graph, before any device: which output is shown, how large, which passes distort.
  const GraphArgs first = graph_args(a, nullptr, "", nullptr);
  const GraphSession look = tool::open_graph(first, false);
  if (look.plan.outputs.empty()) throw InputError(first.graph + ": the graph has no outputs to show");
  const std::string output = a.output.empty() ? look.plan.outputs.front() : a.output;
  const int out_index = look.plan.find_resource(output);
  if (out_index < 0 || std::find(look.plan.outputs.begin(), look.plan.outputs.end(), output) == look.plan.outputs.end())
    throw InputError("--output " + output + ": the graph has no output of that name");
  const Extent panel = look.plan.resources[size_t(out_index)].size;

  Window window({a.monitor, a.window.empty() ? Extent{} : parse_size(a.window), panel});
  HeadInput head(a.head, window);
  gpu::ContextOptions co;
  co.device = a.device;
  co.instance_extensions = Window::required_instance_extensions();
  co.device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  co.make_surface = [&](VkInstance instance) { return window.create_surface(instance); };
  gpu::Context ctx(co);
  std::fprintf(stderr, "device: %s\nwindow: %s\nhead: %s\n", ctx.description().c_str(), window.description().c_str(),
               head.description().c_str());
  gpu::Swapchain swapchain(ctx, window.framebuffer(), {*mode, uint32_t(a.frames_in_flight + 1)});
  GraphArgs args = graph_args(a, &look.desc, output, &swapchain);
  std::unique_ptr<Shown> shown = show(ctx, args, output, swapchain, a.frames_in_flight);
  SyncObjects sync(ctx, size_t(frame_slots(swapchain, a.frames_in_flight)), swapchain.images().size());
  std::vector<std::string> pass_names;
  for (const graph::PlannedPass& p : shown->session.plan.passes) pass_names.push_back(p.name);
  FrameStats stats(pass_names, window.refresh_hz(), a.stats_csv);
  const double frame_clock_hz = a.fps > 0 ? a.fps : window.refresh_hz();

  // After a wait (a swapchain rebuilt, a reload, a screenshot), a frame not yet submitted is expected one interval
  // after the wait's end rather than after the last present, and the interval that holds the wait is left out of the
  // average (the statistics keep it: the panel did wait).
  double last_present_s = 0, interval_s = 1.0 / window.refresh_hz();
  double resumed_s = NAN;
  auto resumed = [&] { resumed_s = tracking::steady_now_s(); };
  auto recreate = [&] {
    for (const auto& done : shown->executor->finish()) stats.completed(done);
    do {
      window.wait_while_minimised();
      if (window.should_close()) return;
    } while (!swapchain.recreate(window.framebuffer()));
    shown->executor->bind_import(output, {swapchain.images(), {swapchain.extent().width, swapchain.extent().height}});
    // Render-done semaphores are only ever added: one a present still waits on must not be destroyed.
    if (swapchain.images().size() > sync.rendered.size()) sync.grow(sync.rendered, swapchain.images().size());
    std::fprintf(stderr, "swapchain recreated: %ux%u\n", swapchain.extent().width, swapchain.extent().height);
    resumed();
  };
  if (!screenshots.empty() && !(swapchain.usage() & VK_IMAGE_USAGE_TRANSFER_SRC_BIT))
    throw RuntimeFailure("--screenshot: this window's swapchain images cannot be read back (no transfer-source usage)");
  const double start_s = tracking::steady_now_s();
  last_present_s = start_s;
  auto watched = mtime(args.graph);
  double last_watch_s = start_s;
  for (long long f = 0; (a.frames == 0 || f < a.frames) && !window.should_close(); ++f) {
    window.poll();
    if (window.minimised()) {
      // Nothing to draw into while minimised: wait, then rebuild for the window as it comes back.
      std::fprintf(stderr, "minimised: waiting\n");
      recreate();
    } else if (const VkExtent2D fb = window.framebuffer();
               fb.width != swapchain.extent().width || fb.height != swapchain.extent().height) {
      recreate();  // resized, where the surface does not report it as out of date
    }
    if (window.should_close()) break;
    if (a.watch && tracking::steady_now_s() - last_watch_s > 0.5) {
      last_watch_s = tracking::steady_now_s();
      if (const auto t = mtime(args.graph); t != watched) {
        watched = t;
        try {
          for (const auto& done : shown->executor->finish()) stats.completed(done);
          // The graph as it is now: its distort passes, by their names now, get timewarp.
          const GraphSession fresh = tool::open_graph(graph_args(a, nullptr, "", nullptr), false);
          GraphArgs fresh_args = graph_args(a, &fresh.desc, output, &swapchain);
          shown = show(ctx, fresh_args, output, swapchain, a.frames_in_flight);
          sync.grow(sync.acquired, size_t(frame_slots(swapchain, a.frames_in_flight)));
          args = std::move(fresh_args);
          resumed();
          std::vector<std::string> names;
          for (const graph::PlannedPass& p : shown->session.plan.passes) names.push_back(p.name);
          stats.set_pass_names(names);
          std::fprintf(stderr, "reloaded %s\n", args.graph.c_str());
        } catch (const InputError& e) {
          std::fputs(e.diagnostics().format().c_str(), stderr);
          std::fprintf(stderr, "hmdview: %s is broken; still showing the last good graph\n", args.graph.c_str());
        }
      }
    }
    graph::Executor& ex = *shown->executor;
    for (const auto& done : ex.free_next_slot()) stats.completed(done);
    const int slot = ex.next_slot();
    const gpu::Acquired image = swapchain.acquire(sync.acquired[size_t(slot)]);
    if (image.status == gpu::AcquireStatus::out_of_date) {
      recreate();
      --f;
      continue;
    }
    // The frame is expected on screen one frame interval after the last present (or at frame / refresh of a
    // recording on the frame clock).
    const double display_s =
        head.frame_clock() ? double(f) / frame_clock_hz : (std::isnan(resumed_s) ? last_present_s : resumed_s) + interval_s;
    graph::FrameInputs in;
    in.frame = f;
    in.time_s = head.frame_clock() ? display_s : display_s - start_s;
    if (const auto p = head.pose_at(display_s)) {
      in.head = p->pose;
      in.pose_sample_time_s = p->sample_time_s;
    }
    double late_sample_s = NAN;
    if (a.timewarp)
      in.late_head = [&]() -> std::optional<optics::HeadPose> {
        const auto p = head.pose_at(display_s);
        if (!p) return in.head;
        late_sample_s = p->sample_time_s;
        return p->pose;
      };
    const auto submitted = ex.submit(in, {{{output, image.index}}, sync.acquired[size_t(slot)], sync.rendered[image.index]});
    if (const auto it = screenshots.find(f); it != screenshots.end()) {
      for (const auto& done : ex.finish()) stats.completed(done);
      write_screenshot(ctx, swapchain.images()[image.index], swapchain.format(), swapchain.extent(), it->second);
      std::fprintf(stderr, "wrote %s (frame %lld)\n", it->second.c_str(), f);
      screenshots.erase(it);
      resumed();
    }
    const bool fine = swapchain.present(image.index, sync.rendered[image.index]);
    const double now_s = tracking::steady_now_s();
    FrameRecord r;
    r.frame = f;
    r.t_s = now_s - start_s;
    r.interval_ms = (now_s - last_present_s) * 1e3;
    if (!head.frame_clock() && !std::isnan(in.pose_sample_time_s)) {
      r.sample_s = in.pose_sample_time_s - start_s;
      r.latency_ms = (now_s - in.pose_sample_time_s) * 1e3;
    }
    if (!head.frame_clock() && !std::isnan(late_sample_s)) r.late_latency_ms = (now_s - late_sample_s) * 1e3;
    if (f > 0 && std::isnan(resumed_s)) interval_s = 0.9 * interval_s + 0.1 * (now_s - last_present_s);
    resumed_s = NAN;
    last_present_s = now_s;
    stats.presented(r);
    for (const auto& done : submitted) stats.completed(done);
    stats.print_second(stderr);
    if (!fine || image.status == gpu::AcquireStatus::suboptimal) recreate();
    if (head.ended() && !head.frame_clock()) {
      std::fprintf(stderr, "the head tracker's stream ended\n");
      break;
    }
  }
  for (const auto& done : shown->executor->finish()) stats.completed(done);
  stats.print_summary(stdout);
  // A screenshot whose frame never came (the window closed, the tracker's stream ended) is a failure, not silence.
  for (const auto& [frame, file] : screenshots)
    std::fprintf(stderr, "hmdview: error: --screenshot %lld=%s: the run ended before frame %lld\n", frame, file.c_str(), frame);
  if (a.head.mouse) std::printf("mouse look: yaw %.1f, pitch %.1f deg at the end\n", window.yaw_deg(), window.pitch_deg());
  stats.finish_csv();
  return ctx.validation_errors() > 0 || !screenshots.empty() ? 1 : 0;
}

}  // namespace vrg::hmdview
