// `silimp batch MANIFEST.json [--out-dir DIR]`: many renders in one process.
// Each input is loaded once, and prepared once for each set of style options
// its jobs use; every view of it reuses that work (SceneRenderer). Jobs run
// on the thread pool, write atomically, and are recorded in a journal beside
// the outputs, so a rerun skips what is complete. A job that fails (a bad
// input file) is reported and stops no other (docs/cli.md).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/clock_text.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "io/load.hpp"
#include "io/scene_json.hpp"
#include "io/text_file.hpp"
#include "render_options.hpp"

namespace silimp::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct BatchOptions {
  std::string manifest, outDir;
  bool strict = false;
  bool plan = false;  // print the work as JSON instead of doing it
  CommonOptions common;
};

struct Job {
  RenderCliOptions o;
  // The scene file's keys the job sets (camera, lights, style, output): the
  // manifest's "defaults" with the job's own merged over them.
  json settings = json::object();
  std::string fingerprint;  // of the job and its input file: a changed one renders again
  bool complete = false;    // the journal has it and its files are there
};

// The settings' keys a prepared scene depends on, and those of the view.
json settingsPart(const json& settings, std::initializer_list<const char*> keys) {
  json part = json::object();
  for (const char* k : keys)
    if (settings.contains(k)) part[k] = settings[k];
  return part;
}

// The jobs of one input that share a prepared scene.
struct Preparation {
  RenderCliOptions options;
  json look;  // settingsPart(settings, {"lights", "style"})
  std::vector<std::size_t> jobs;
};
struct InputJobs {
  std::string input;
  std::vector<Preparation> preparations;
};

std::string hex(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

// FNV-1a over the job's words and its input's size and time.
std::string fingerprintOf(const std::string& input, const std::vector<std::string>& words) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&](const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
    h = (h ^ 0xff) * 0x100000001b3ull;
  };
  for (const std::string& w : words) mix(w);
  std::error_code ec;
  const auto size = fs::file_size(input, ec);
  mix(ec ? "-" : std::to_string(size));
  const auto time = fs::last_write_time(input, ec);
  mix(ec ? "-" : std::to_string(time.time_since_epoch().count()));
  return hex(h);
}

std::string resolved(const fs::path& base, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (base / path).lexically_normal().string();
}

// A job's render options: its input and output, then the manifest's common
// args and its own (which win where both give one), read by render's own
// parser.
RenderCliOptions parseJob(const std::string& where, const std::string& input, const std::string& output,
                          const std::vector<std::string>& args) {
  RenderCliOptions o;
  CLI::App app{"render"};
  addRenderOptions(app, o);
  // A job's own value of an option overrides the manifest's common one.
  for (CLI::Option* opt : app.get_options())
    if (opt->get_items_expected_max() <= 1) opt->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  std::vector<std::string> words{input, "-o", output};
  words.insert(words.end(), args.begin(), args.end());
  std::reverse(words.begin(), words.end());  // CLI11 takes them last first
  try {
    app.parse(words);
  } catch (const CLI::ParseError& e) {
    throw InputError(where + ": " + e.what());
  }
  return o;
}

std::vector<std::string> stringsOf(const json& j, const std::string& where) {
  if (!j.is_array()) throw InputError(where + " must be a list of strings");
  std::vector<std::string> out;
  for (const json& w : j) {
    if (!w.is_string()) throw InputError(where + " must be a list of strings");
    out.push_back(w.get<std::string>());
  }
  return out;
}

// The journal: one JSON object per line, appended as each job ends.
class Journal {
 public:
  explicit Journal(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_);
    std::string line;
    while (std::getline(in, line)) {
      const json e = json::parse(line, nullptr, false);
      // A line cut short by a kill is skipped.
      if (e.is_object() && e.value("status", "") == "done" && e.contains("output") && e.contains("fingerprint"))
        done_[e["output"].get<std::string>()] = e["fingerprint"].get<std::string>();
    }
  }
  bool has(const std::string& output, const std::string& fingerprint) const {
    const auto it = done_.find(output);
    return it != done_.end() && it->second == fingerprint;
  }
  void record(const json& entry) {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::ofstream out(path_, std::ios::app);
    out << entry.dump() << '\n';
    out.flush();
    if (!out) throw std::runtime_error(path_ + ": cannot append to the journal");
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<std::string, std::string> done_;
  std::mutex mutex_;
};

int runBatch(const BatchOptions& b) {
  const json manifest = json::parse(readTextFile(b.manifest), nullptr, false);
  if (!manifest.is_object() || !manifest.contains("jobs") || !manifest["jobs"].is_array())
    throw InputError(b.manifest + ": not a batch manifest (a JSON object with a \"jobs\" list; docs/cli.md)");
  const fs::path base = fs::absolute(b.manifest).parent_path();
  const fs::path outDir = b.outDir.empty() ? base : fs::absolute(b.outDir);
  const std::vector<std::string> common =
      manifest.contains("args") ? stringsOf(manifest["args"], b.manifest + ": \"args\"") : std::vector<std::string>{};
  const json defaults = manifest.contains("defaults") ? manifest["defaults"] : json::object();
  if (!defaults.is_object()) throw InputError(b.manifest + ": \"defaults\" must be an object of scene file keys");
  for (const auto& [key, value] : defaults.items())
    if (key != "camera" && key != "lights" && key != "style" && key != "output")
      throw InputError(b.manifest + ": defaults: unknown key \"" + key + "\" (expected camera, lights, style, output)");

  // Every job is read and checked before any work.
  std::vector<Job> jobs;
  std::map<std::string, std::size_t> byOutput;
  for (std::size_t i = 0; i < manifest["jobs"].size(); ++i) {
    const json& j = manifest["jobs"][i];
    const std::string where = b.manifest + ": job " + std::to_string(i + 1);
    // The picture is "picture", or "output" when that is a file name (not a scene's output size).
    const char* pictureKey = j.is_object() && j.contains("picture") ? "picture" : "output";
    if (!j.is_object() || !j.contains("input") || !j["input"].is_string() || !j.contains(pictureKey) ||
        !j[pictureKey].is_string())
      throw InputError(where + ": needs \"input\" and \"picture\" (or \"output\") strings");
    std::vector<std::string> args = common;
    if (j.contains("args")) {
      const std::vector<std::string> own = stringsOf(j["args"], where + ": \"args\"");
      args.insert(args.end(), own.begin(), own.end());
    }
    const std::string input = resolved(base, j["input"].get<std::string>());
    const std::string output = resolved(outDir, j[pictureKey].get<std::string>());
    Job job{parseJob(where, input, output, args), defaults, {}, false};
    for (const std::string k : {"camera", "lights", "style", "output"}) {
      if (!j.contains(k) || (k == "output" && j[k].is_string())) continue;
      if (job.settings.contains(k) && job.settings[k].is_object() && j[k].is_object())
        job.settings[k].merge_patch(j[k]);  // a job's keys override the defaults' one by one
      else
        job.settings[k] = j[k];
    }
    try {
      Scene scratch;
      applySceneSettings(settingsPart(job.settings, {"camera", "lights", "style", "output"}), scratch);
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
    job.o.linesJson = resolved(outDir, job.o.linesJson);
    job.o.plot.statsJson = resolved(outDir, job.o.plot.statsJson);
    job.o.common = b.common;
    job.o.strict = b.strict;
    try {
      checkOutputs(job.o);
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
    for (const std::string& out : {job.o.output, job.o.linesJson}) {
      if (out.empty()) continue;
      const auto [it, fresh] = byOutput.emplace(out, i);
      if (!fresh) throw InputError(where + ": writes " + out + ", as job " + std::to_string(it->second + 1) + " does");
    }
    std::vector<std::string> words{input, output};
    words.insert(words.end(), args.begin(), args.end());
    if (!job.settings.empty()) words.push_back(job.settings.dump());
    job.fingerprint = fingerprintOf(input, words);
    jobs.push_back(std::move(job));
  }

  Journal journal((outDir / "silimp-batch.journal").string());
  std::size_t already = 0;
  for (Job& job : jobs) {
    job.complete = journal.has(job.o.output, job.fingerprint) && fs::exists(job.o.output) &&
                   (job.o.linesJson.empty() || fs::exists(job.o.linesJson));
    already += job.complete;
  }

  // Grouped by input, then by the options its preparation reads, in manifest order.
  std::vector<InputJobs> groups;
  std::map<std::string, std::size_t> groupOf;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (jobs[i].complete) continue;
    const auto [it, fresh] = groupOf.emplace(jobs[i].o.input, groups.size());
    if (fresh) groups.push_back({jobs[i].o.input, {}});
    std::vector<Preparation>& preps = groups[it->second].preparations;
    const RenderCliOptions key = preparationOptions(jobs[i].o);
    const json look = settingsPart(jobs[i].settings, {"lights", "style"});
    auto p = std::find_if(preps.begin(), preps.end(),
                          [&](const Preparation& q) { return q.options == key && q.look == look; });
    if (p == preps.end()) p = preps.insert(preps.end(), Preparation{key, look, {}});
    p->jobs.push_back(i);
  }

  if (b.plan) {
    // What a distributed runner needs to hand out the same work (docs/distributed.md).
    json plan{{"journal", journal.path()}, {"jobs", json::array()}, {"groups", json::array()}};
    for (const Job& job : jobs)
      plan["jobs"].push_back({{"output", job.o.output}, {"fingerprint", job.fingerprint}, {"complete", job.complete}});
    for (const InputJobs& g : groups) {
      std::vector<std::size_t> ids;
      for (const Preparation& p : g.preparations) ids.insert(ids.end(), p.jobs.begin(), p.jobs.end());
      std::sort(ids.begin(), ids.end());
      plan["groups"].push_back({{"input", g.input}, {"jobs", ids}});
    }
    std::printf("%s\n", plan.dump().c_str());
    return kExitOk;
  }
  fs::create_directories(outDir);

  const std::size_t pending = jobs.size() - already;
  std::mutex report;
  std::size_t finished = 0, failed = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const bool bar = !b.common.quiet && ::isatty(STDERR_FILENO);
  auto ended = [&](const Job& job, const std::string& error) {
    json entry{{"output", job.o.output}, {"input", job.o.input}, {"fingerprint", job.fingerprint}};
    entry["status"] = error.empty() ? "done" : "failed";
    if (!error.empty()) entry["error"] = error;
    journal.record(entry);
    const std::lock_guard<std::mutex> lock(report);
    ++finished;
    if (!error.empty()) {
      ++failed;
      std::fprintf(stderr, "%ssilimp: batch: %s: %s\n", bar ? "\r\033[K" : "", job.o.output.c_str(), error.c_str());
    }
    if (bar) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "\r[batch] %zu/%zu jobs, %zu failed, %.1f jobs/s, %s left\033[K", finished, pending, failed,
                   finished / std::max(s, 1e-9), clockText(s / double(finished) * double(pending - finished)).c_str());
      std::fflush(stderr);
    }
  };
  // A job's own failure, as the one line the render command would print.
  auto attempt = [&](const Job& job, const std::function<void()>& work) {
    try {
      work();
      ended(job, "");
    } catch (const InputError& e) {
      ended(job, e.what());
    } catch (const std::bad_alloc&) {
      ended(job, job.o.input + ": out of memory");
    } catch (const std::exception& e) {
      ended(job, job.o.input + ": " + e.what());
    }
  };

  ThreadLimit threads(b.common.threads);
  parallelFor(groups.size(), 1, [&](std::size_t g0, std::size_t g1) {
    for (std::size_t g = g0; g < g1; ++g) {
      const InputJobs& group = groups[g];
      // A failure to load or prepare fails each job it was for, with the same line.
      auto failAll = [&](std::span<const std::size_t> ids, const std::exception_ptr& error) {
        for (std::size_t i : ids) attempt(jobs[i], [&] { std::rethrow_exception(error); });
      };
      std::optional<Scene> loaded;
      try {
        loaded = loadScene(group.input);
        reportReadingLosses(*loaded, b.strict);
      } catch (...) {
        const std::exception_ptr error = std::current_exception();
        for (const Preparation& p : group.preparations) failAll(p.jobs, error);
        continue;
      }
      for (const Preparation& p : group.preparations) {
        std::optional<SceneRenderer> renderer;
        try {
          Scene scene = *loaded;
          applySceneSettings(p.look, scene);  // the manifest's, then the job's options over them
          applyStyleOptions(p.options, scene);
          RenderOptions ro;
          ro.bufferScale = p.options.scale;
          const ViewRequest own = viewOf(p.options, scene);
          renderer.emplace(std::move(scene), ro);
          settleDensity(p.options, *renderer, own.width, own.height);
        } catch (...) {
          failAll(p.jobs, std::current_exception());
          continue;
        }
        parallelFor(p.jobs.size(), 1, [&](std::size_t a, std::size_t e) {
          for (std::size_t k = a; k < e; ++k) {
            const Job& job = jobs[p.jobs[k]];
            attempt(job, [&] {
              for (const std::string& out : {job.o.output, job.o.linesJson})
                if (!out.empty()) fs::create_directories(fs::path(out).parent_path());
              Scene framing;  // the view's part of a scene: its camera and size, then the job's
              framing.camera = loaded->camera;
              framing.width = loaded->width;
              framing.height = loaded->height;
              applySceneSettings(settingsPart(job.settings, {"camera", "output"}), framing);
              writeRenderOutputs(job.o, *renderer, renderer->render(viewOf(job.o, framing)));
            });
          }
        });
      }
    }
  });
  if (bar) std::fputs("\r\033[K", stderr);
  if (!b.common.quiet) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "silimp: batch %s: %zu written, %zu failed, %zu already complete; %.1f s (journal %s)\n",
                 b.manifest.c_str(), finished - failed, failed, already, s, journal.path().c_str());
  }
  return failed == 0 ? kExitOk : kExitFailure;
}

const CommandRegistration reg(
    35, "batch", "Many renders from a manifest, each input loaded and prepared once", [](CLI::App& sub) {
      auto o = std::make_shared<BatchOptions>();
      sub.add_option("MANIFEST", o->manifest,
                     "JSON: {\"args\": [...], \"jobs\": [{\"input\": FILE, \"output\": FILE, \"args\": [...]}]}, "
                     "args being render's options")
          ->required();
      sub.add_option("--out-dir", o->outDir,
                     "Folder the outputs and the journal go to (default: the manifest's); inputs are read "
                     "from the manifest's folder");
      addThreadsOption(sub, o->common);
      addStrictOption(sub, o->strict);
      sub.add_flag("--quiet", o->common.quiet, "No progress bar or summary on stderr (job failures still)");
      sub.add_flag("--plan", o->plan,
                   "Check the manifest and print the work as JSON (the journal, each job's output, fingerprint "
                   "and completeness, the jobs still to do grouped by input) without rendering");
      sub.footer(
          "Exit status: 0 every job written, 1 some failed (each named on stderr and in the journal),\n"
          "2 a bad manifest (nothing is rendered). A rerun skips the jobs the journal has as done whose\n"
          "files are there (see docs/cli.md).");
      return [o] { return runBatch(*o); };
    });

}  // namespace
}  // namespace silimp::cli
