// play: watch what an agent learned. Renders a saved actor (or two side by side, or a random
// policy) on its task offscreen, with MuJoCo's renderer on OSMesa, and encodes the frames to an
// MP4 and/or a GIF with ffmpeg. Each panel shows its label, the step and the return so far.
//
//   play --task Hopper --actor runs/ch07/Hopper/seed1/actor.bin --gif hopper.gif
//   play --task Hopper --actor RUN/actors/step_N/actor.bin --actor RUN/actors/step_N/actor_target.bin --mp4 a.mp4
//   play --task Ant --random --episodes 3 --gif ant.gif
//
// The policy acts as in an evaluation: action = max_action * actor(observation), no noise. Episode
// e of every panel starts from the same state, drawn from the stream "play/reset" of --seed, so two
// actors are compared on the same start. Prints one JSON line: the frames, each episode's return
// and length per panel, and the FNV-1a 64 hash of the raw frames (same seed, same frames).
#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "io/cli.hpp"
#include "io/process.hpp"
#include "nn/serialize.hpp"
#include "random/rng.hpp"
#include "tasks/mujoco_task.hpp"

namespace fs = std::filesystem;

namespace {

using rl::UsageError;

struct Settings {
  std::string task;
  std::vector<fs::path> actors;
  std::vector<std::string> labels;
  bool random = false;
  int episodes = 1;
  std::uint64_t seed = 1;
  std::string camera = "track";
  int width = 320, height = 240;  // of one panel
  int fps = 25;
  int every = 0;       // render every k-th step; 0: as near real time as the frame rate allows
  int max_frames = 0;  // 0: every frame of every episode
  fs::path mp4, gif;
  bool no_contact_forces = false;
  bool shadows = false;
};

// The view each task's Gym viewer_setup chose: which body the camera follows, how far it stands
// (a multiple of the model's extent, or metres), and the height it looks at.
struct View {
  int body;
  double extent_factor;  // distance = extent_factor * stat.extent, unless distance > 0
  double distance;
  double lookat_z;       // NaN: the body's own height
  double elevation;
};
View gym_view(const std::string& task) {
  const double body_z = std::nan("");
  if (task == "Hopper") return {1, 0.75, 0, 1.15, -20};
  if (task == "Walker2d") return {1, 0.5, 0, 1.15, -20};
  if (task == "HalfCheetah" || task == "Ant") return {1, 0.5, 0, body_z, -45};
  if (task == "InvertedPendulum") return {0, 1.0, 0, body_z, -45};
  return {0, 0, 4.1225, 0.1225, -45};  // InvertedDoublePendulum
}

// One policy on its own copy of the task, and what its panel shows.
struct Panel {
  std::string label;
  std::unique_ptr<rl::MujocoTask> task;
  std::unique_ptr<rl::nn::SavedNetwork> actor;  // null: random actions
  std::vector<double> action;
  rl::nn::Matrix obs;  // the actor's input, (obs_dim x 1), kept between steps
  double ret = 0;
  bool done = false;
  mjvCamera camera;
};

std::string default_label(const rl::nn::SavedNetwork& saved) {
  if (saved.prefix == "actor.") return "online";
  if (saved.prefix == "actor_target.") return "target";
  return saved.prefix.empty() ? "actor" : saved.prefix.substr(0, saved.prefix.size() - 1);
}

// The offscreen renderer: an OSMesa context, MuJoCo's scene and its GL context, and one frame of
// every panel side by side, read back top row first.
class Renderer {
 public:
  Renderer(const rl::MujocoTask& task, int panel_width, int height, int panels, bool shadows)
      : width_(panel_width * panels), height_(height), panel_width_(panel_width) {
    osmesa_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
    if (!osmesa_) throw std::runtime_error("play: OSMesa could not create a context");
    buffer_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4);
    if (!OSMesaMakeCurrent(osmesa_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw std::runtime_error("play: OSMesa could not make its context current");
    // The offscreen buffer's size is the model's; a copy of the model gets the frame's size.
    model_ = mj_copyModel(nullptr, task.model());
    model_->vis.global.offwidth = width_;
    model_->vis.global.offheight = height_;
    data_ = mj_makeData(model_);
    mjv_defaultOption(&option_);
    mjv_defaultScene(&scene_);
    mjv_makeScene(model_, &scene_, 2000);
    mjr_defaultContext(&context_);
    mjr_makeContext(model_, &context_, height_ >= 400 ? mjFONTSCALE_150 : mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    if (context_.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("play: no offscreen buffer");
    scene_.flags[mjRND_SHADOW] = shadows;
    scene_.flags[mjRND_REFLECTION] = shadows;
    // The task models carry no colours or textures (they were written for the physics), so the
    // renderer paints them: Gym's tan bodies, a pale floor. Only this copy of the model changes.
    for (int g = 0; g < model_->ngeom; ++g) {
      const float tan[4] = {0.8f, 0.6f, 0.4f, 1}, floor[4] = {0.93f, 0.93f, 0.9f, 1};
      std::copy_n(model_->geom_type[g] == mjGEOM_PLANE ? floor : tan, 4, model_->geom_rgba + 4 * g);
      if (model_->geom_type[g] == mjGEOM_PLANE) floor_z_ = model_->geom_pos[3 * g + 2];
    }
    rgb_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3);
    frame_.resize(rgb_.size());
  }
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  ~Renderer() {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    mj_deleteData(data_);
    mj_deleteModel(model_);
    OSMesaDestroyContext(osmesa_);
  }

  // Draws panel i: the task's simulator state (copied, so rendering never touches the episode),
  // then its text in the top left corner.
  void draw(int i, const rl::MujocoTask& task, mjvCamera& camera, const std::string& labels,
            const std::string& values) {
    mj_copyData(data_, model_, task.data());
    mjv_updateScene(model_, data_, &option_, nullptr, &camera, mjCAT_ALL, &scene_);
    add_tiles(camera.lookat);
    const mjrRect viewport{i * panel_width_, 0, panel_width_, height_};
    mjr_render(viewport, &scene_, &context_);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels.c_str(), values.c_str(), &context_);
  }
  // The whole frame as RGB rows, top row first (OpenGL reads bottom-up).
  const std::vector<unsigned char>& read() {
    mjr_readPixels(rgb_.data(), nullptr, mjrRect{0, 0, width_, height_}, &context_);
    const std::size_t row = static_cast<std::size_t>(width_) * 3;
    for (int y = 0; y < height_; ++y)
      std::copy_n(rgb_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row,
                  frame_.data() + static_cast<std::size_t>(y) * row);
    return frame_;
  }
  int width() const { return width_; }
  int height() const { return height_; }
  const mjModel* model() const { return model_; }

 private:
  // A checkerboard of 1 m tiles on the floor around the point the camera looks at: without it a
  // tracked body running on a plain floor would look as if it stood still. The pendulums have no
  // floor; for them the tiles are a backdrop half a metre below the rail, only drawn.
  void add_tiles(const mjtNum* lookat) {
    const int reach = 12;
    const double cx = std::floor(lookat[0]), cy = std::floor(lookat[1]);
    for (int i = -reach; i < reach; ++i)
      for (int j = -reach; j < reach; ++j) {
        if (scene_.ngeom >= scene_.maxgeom) return;
        const double x = cx + i, y = cy + j;
        const bool dark = (static_cast<long long>(x) + static_cast<long long>(y)) % 2 != 0;
        const mjtNum size[3] = {0.5, 0.5, 0.0005}, pos[3] = {x + 0.5, y + 0.5, floor_z_};
        const mjtNum rot[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        const float rgba[4] = {dark ? 0.55f : 0.8f, dark ? 0.6f : 0.83f, dark ? 0.65f : 0.86f, 1};
        mjv_initGeom(&scene_.geoms[scene_.ngeom++], mjGEOM_BOX, size, pos, rot, rgba);
      }
  }

  int width_, height_, panel_width_;
  OSMesaContext osmesa_ = nullptr;
  std::vector<unsigned char> buffer_, rgb_, frame_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  mjvOption option_;
  mjvScene scene_;
  mjrContext context_;
  double floor_z_ = -0.5;  // the height of the model's floor plane, if it has one
};

void set_camera(mjvCamera& cam, const std::string& task_name, const std::string& which, const mjModel* m) {
  mjv_defaultCamera(&cam);
  if (which == "track" || which == "fixed") {
    const View v = gym_view(task_name);
    cam.type = which == "track" && v.body > 0 ? mjCAMERA_TRACKING : mjCAMERA_FREE;
    cam.trackbodyid = v.body;
    cam.distance = v.distance > 0 ? v.distance : v.extent_factor * m->stat.extent;
    cam.elevation = v.elevation;
    for (int k = 0; k < 3; ++k) cam.lookat[k] = m->stat.center[k];
    if (!std::isnan(v.lookat_z)) cam.lookat[2] = v.lookat_z;
    return;
  }
  const int id = mj_name2id(m, mjOBJ_CAMERA, which.c_str());
  if (id < 0) {
    std::vector<std::string> names{"track", "fixed"};
    for (int c = 0; c < m->ncam; ++c) names.emplace_back(mj_id2name(m, mjOBJ_CAMERA, c));
    throw UsageError(
        fmt::format("--camera: '{}' is not a camera of {}; allowed: {}", which, task_name, fmt::join(names, ", ")));
  }
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = id;
}

// ffmpeg reading raw RGB frames on its standard input and writing the outputs asked for, each to a
// temporary name first: a failed or interrupted encoding never leaves a half-written file.
class Encoder {
 public:
  Encoder(const Settings& s, int width, int height) : s_(s) {
    if (rl::run_command("command -v ffmpeg").status != 0)
      throw UsageError("play: ffmpeg is not installed (scripts/setup installs it)");
    // 64 colours, ordered dithering, and only the changed rectangle of each frame: small files.
    const std::string gif_filter =
        "palettegen=max_colors=64:stats_mode=diff[p];[g0][p]paletteuse=dither=bayer:bayer_scale=5:diff_mode=rectangle";
    std::string outputs;
    const std::string h264 = "-c:v libx264 -pix_fmt yuv420p -preset medium -crf 23 -threads 1 -f mp4";
    if (!s.mp4.empty() && !s.gif.empty())
      outputs = fmt::format("-filter_complex {} -map [m] {} {} -map [g] -f gif {}",
                            rl::shell_quote("[0:v]split=3[m][g1][g0];[g1]" + gif_filter + "[g]"), h264,
                            rl::shell_quote(partial(s.mp4)), rl::shell_quote(partial(s.gif)));
    else if (!s.mp4.empty())
      outputs = fmt::format("{} {}", h264, rl::shell_quote(partial(s.mp4)));
    else
      outputs = fmt::format("-filter_complex {} -f gif {}", rl::shell_quote("[0:v]split[g1][g0];[g1]" + gif_filter),
                            rl::shell_quote(partial(s.gif)));
    const std::string command = fmt::format(
        "ffmpeg -nostdin -hide_banner -loglevel error -y -f rawvideo -pixel_format rgb24 -video_size {}x{} -framerate "
        "{} -i - {}",
        width, height, s.fps, outputs);
    std::signal(SIGPIPE, SIG_IGN);  // if ffmpeg dies, fwrite fails and we say so
    pipe_ = popen(command.c_str(), "w");
    if (!pipe_) throw std::runtime_error("play: could not start ffmpeg");
  }
  Encoder(const Encoder&) = delete;
  Encoder& operator=(const Encoder&) = delete;
  ~Encoder() {
    if (pipe_) pclose(pipe_);
    remove_partials();
  }
  void write(const std::vector<unsigned char>& frame) {
    if (std::fwrite(frame.data(), 1, frame.size(), pipe_) != frame.size())
      throw std::runtime_error("play: ffmpeg stopped reading frames (its message is above)");
  }
  // Waits for ffmpeg and moves the finished files to their names.
  void finish() {
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    if (status != 0)
      throw std::runtime_error(fmt::format("play: ffmpeg failed (status {}; its message is above)", status));
    for (const fs::path* p : {&s_.mp4, &s_.gif})
      if (!p->empty()) fs::rename(partial(*p), *p);
  }

 private:
  static std::string partial(const fs::path& p) { return p.string() + ".partial"; }
  void remove_partials() {
    std::error_code ignored;
    for (const fs::path* p : {&s_.mp4, &s_.gif})
      if (!p->empty()) fs::remove(partial(*p), ignored);
  }
  const Settings& s_;
  FILE* pipe_ = nullptr;
};

// The actions of panel p for its current observation.
void act(Panel& p, rl::Rng& action_rng) {
  rl::MujocoTask& task = *p.task;
  if (!p.actor) {
    for (std::size_t i = 0; i < p.action.size(); ++i)
      p.action[i] = action_rng.uniform(task.act_low()[i], task.act_high()[i]);
    return;
  }
  rl::nn::Matrix& obs = p.obs;
  obs.resize(task.obs_dim(), 1);
  for (int i = 0; i < task.obs_dim(); ++i)
    obs(i, 0) = static_cast<float>(task.observation()[i]);
  const rl::nn::MatrixMap a = p.actor->net.forward(obs);
  for (std::size_t i = 0; i < p.action.size(); ++i)
    p.action[i] = static_cast<double>(a(static_cast<Eigen::Index>(i), 0)) * task.act_high()[i];
}

std::vector<Panel> make_panels(const Settings& s) {
  rl::TaskOptions options;
  options.contact_forces = !s.no_contact_forces;
  std::vector<Panel> panels;
  auto add = [&](std::unique_ptr<rl::nn::SavedNetwork> actor, std::string label) {
    Panel p;
    p.task = rl::make_task(s.task, options);
    p.action.resize(p.task->act_dim());
    for (int i = 0; i < p.task->act_dim(); ++i)
      if (p.task->act_low()[i] != -p.task->act_high()[i])
        throw UsageError(s.task + ": play needs symmetric action bounds, as the training loop does");
    if (actor && (actor->net.in() != p.task->obs_dim() || actor->net.out() != p.task->act_dim()))
      throw UsageError(fmt::format("--actor: the network maps {} numbers to {}; {} has {} observations and {} actions",
                                   actor->net.in(), actor->net.out(), s.task, p.task->obs_dim(), p.task->act_dim()));
    p.actor = std::move(actor);
    p.label = std::move(label);
    panels.push_back(std::move(p));
  };
  if (s.random) add(nullptr, s.labels.empty() ? "random" : s.labels[0]);
  for (std::size_t i = 0; i < s.actors.size(); ++i) {
    auto saved = std::make_unique<rl::nn::SavedNetwork>(rl::nn::load_network(s.actors[i]));
    const std::string label = i < s.labels.size() ? s.labels[i] : default_label(*saved);
    add(std::move(saved), label);
  }
  return panels;
}

void check_settings(const Settings& s) {
  if (s.random == !s.actors.empty()) throw UsageError("give one or two --actor files, or --random");
  if (s.actors.size() > 2) throw UsageError("--actor: at most two actors, side by side");
  const std::size_t panels = s.random ? 1 : s.actors.size();
  if (s.labels.size() > panels)
    throw UsageError(fmt::format("--label: {} labels for {} panels", s.labels.size(), panels));
  if (s.mp4.empty() && s.gif.empty()) throw UsageError("give --mp4 FILE, --gif FILE or both");
  if (s.width % 2 || s.height % 2) throw UsageError("--width and --height must be even (H.264 needs it)");
  for (const fs::path* p : {&s.mp4, &s.gif})
    if (!p->empty() && !p->parent_path().empty() && !fs::is_directory(p->parent_path()))
      throw UsageError(fmt::format("{}: its folder does not exist", p->string()));
}

int play(const Settings& s) {
  check_settings(s);
  std::vector<Panel> panels = make_panels(s);
  const rl::MujocoTask& first = *panels.front().task;
  const int every = s.every > 0 ? s.every : std::max(1, static_cast<int>(std::lround(1.0 / (s.fps * first.dt()))));
  Renderer renderer(first, s.width, s.height, static_cast<int>(panels.size()), s.shadows);
  for (Panel& p : panels) set_camera(p.camera, s.task, s.camera, renderer.model());
  Encoder encoder(s, renderer.width(), renderer.height());

  rl::Rng reset_rng = rl::Rng::stream(s.seed, "play/reset");
  rl::Rng action_rng = rl::Rng::stream(s.seed, "play/actions");
  std::uint64_t hash = rl::fnv1a64(nullptr, 0);
  int frames = 0;
  nlohmann::ordered_json episodes = nlohmann::ordered_json::array();
  auto frame = [&](int step) {
    for (std::size_t i = 0; i < panels.size(); ++i) {
      const Panel& p = panels[i];
      renderer.draw(static_cast<int>(i), *p.task, panels[i].camera, fmt::format("{}\nstep\nreturn", p.label),
                    fmt::format("{}\n{}\n{:.1f}", p.done ? "ended" : "", std::min(step, p.task->steps()), p.ret));
    }
    const auto& rgb = renderer.read();
    hash = rl::fnv1a64(rgb.data(), rgb.size(), hash);
    encoder.write(rgb);
    ++frames;
  };
  auto full = [&] { return s.max_frames > 0 && frames >= s.max_frames; };
  for (int e = 0; e < s.episodes && !full(); ++e) {
    const std::uint64_t start = reset_rng.next_u64();  // every panel starts from the same state
    for (Panel& p : panels) {
      rl::Rng rng(start);
      p.task->reset(rng);
      p.ret = 0;
      p.done = false;
    }
    int step = 0;
    frame(step);
    for (bool running = true; running && !full();) {
      running = false;
      for (Panel& p : panels) {
        if (p.done) continue;
        act(p, action_rng);
        const rl::StepResult r = p.task->step(std::span<const double>(p.action));
        p.ret += r.reward;
        p.done = r.terminated || r.truncated;
        running = running || !p.done;
      }
      ++step;
      if (step % every == 0 || !running) frame(step);
    }
    nlohmann::ordered_json row;
    row["episode"] = e + 1;
    for (const Panel& p : panels) row[p.label] = {{"return", p.ret}, {"length", p.task->steps()}, {"ended", p.done}};
    episodes.push_back(row);
  }
  encoder.finish();
  nlohmann::ordered_json j;
  j["task"] = s.task;
  j["seed"] = s.seed;
  j["frames"] = frames;
  j["width"] = renderer.width();
  j["height"] = renderer.height();
  j["fps"] = s.fps;
  j["every"] = every;
  j["speed"] = every * first.dt() * s.fps;  // 1: real time
  j["episodes"] = episodes;
  j["frames_fnv1a64"] = fmt::format("{:016x}", hash);
  std::cout << j.dump() << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&]() -> int {
    Settings s;
    CLI::App app("Watch a saved actor, two side by side, or a random policy: an MP4 and/or a GIF", program);
    app.add_option("--task", s.task, "Hopper, Walker2d, HalfCheetah, Ant, InvertedPendulum or InvertedDoublePendulum")
        ->required();
    app.add_option("--actor", s.actors,
                   "a network file (a run's actor.bin, actor_target.bin, actors/step_N/...); twice: side by side")
        ->check(CLI::ExistingFile);
    app.add_flag("--random", s.random, "uniform random actions instead of an actor");
    app.add_option("--label", s.labels, "each panel's label (default: online, target or random)");
    app.add_option("--episodes", s.episodes, "episodes, one after the other")->check(CLI::Range(1, 1000));
    app.add_option("--seed", s.seed, "seed of the start states (and of the random actions)");
    app.add_option("--camera", s.camera, "track (follow the body, Gym's view), fixed, or a camera of the model")
        ->capture_default_str();
    app.add_option("--width", s.width, "width of one panel, in pixels (even)")
        ->check(CLI::Range(16, 2048))
        ->capture_default_str();
    app.add_option("--height", s.height, "height, in pixels (even)")
        ->check(CLI::Range(16, 2048))
        ->capture_default_str();
    app.add_option("--fps", s.fps, "frames per second of the video")->check(CLI::Range(1, 120))->capture_default_str();
    app.add_option("--every", s.every, "render every k-th step (0: as near real time as --fps allows)")
        ->check(CLI::Range(0, 1000));
    app.add_option("--max-frames", s.max_frames, "stop after this many frames (0: no limit)")
        ->check(CLI::Range(0, 1000000));
    app.add_option("--mp4", s.mp4, "write an H.264 MP4 here");
    app.add_option("--gif", s.gif, "write a GIF here");
    app.add_flag("--no-contact-forces", s.no_contact_forces, "Ant: as a run made with --no-contact-forces");
    app.add_flag("--shadows", s.shadows, "shadows and reflections (about four times slower)");
    rl::parse_app(app, argc, argv);
    return play(s);
  });
}
