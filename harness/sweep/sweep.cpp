#include "harness/sweep/sweep.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "bench/number_format.hpp"
#include "harness/runner.hpp"
#include "harness/sweep/mpi_world.hpp"
#include "harness/sweep/sweep_figures.hpp"
#include "harness/version.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/io/atomic_file.hpp"
#include "reports/plot.hpp"

namespace railvv::harness::sweep {

namespace {

using nlohmann::json;

const Case& find_case(const CaseRegistry& registry, const std::string& id) {
  for (const Case& c : registry.cases()) {
    if (c.id == id) return c;
  }
  throw SweepError("--case '" + id + "': no such case (`railvv list` shows the ids)");
}

deck::Override integrator_override(const SweepOptions& o) {
  return {"run.integrator", std::string(simulation::to_string(o.integrator)), "--integrator"};
}

// Every override at each of its ends or values, alone, through the scenario reader of every deck
// the case lists: the deck's own errors, before any point runs.
void check_overrides(const Case& c, const SweepOptions& o, const std::filesystem::path& source) {
  for (const std::string& file : c.decks) {
    deck::read_scenario(deck::Deck::load(source / file, {integrator_override(o)}, source));
    for (const Factor& f : o.factors) {
      std::vector<deck::Override::Value> values = f.values;
      if (f.range) values = {f.range->lo, f.range->hi};
      for (const auto& v : values) {
        deck::read_scenario(
            deck::Deck::load(source / file, {integrator_override(o), {f.key, v, "--vary " + f.key + "=" + f.spec_text()}}, source));
      }
    }
  }
}

json command_json(const SweepOptions& o) {
  json vary = json::array();
  for (const Factor& f : o.factors) vary.push_back(f.key + "=" + f.spec_text());
  return {{"case", o.case_id}, {"vary", vary}, {"design", o.design.text()}, {"seed", o.design.seed},
          {"levels", o.design.levels}, {"integrator", simulation::to_string(o.integrator)}};
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json sweep_json(const Case& c, const SweepOptions& o, const std::filesystem::path& source, std::size_t points) {
  json decks = json::object();
  for (const std::string& file : c.decks) decks[file] = read_text(source / file);
  return {{"command", command_json(o)},
          {"command_line", o.command_line},
          {"nominal_decks", decks},
          {"nominal_decks_note", c.decks.empty() ? "the case writes its decks in code (see its source)" : ""},
          {"design", {{"kind", o.design.text()}, {"points", points}, {"seed", o.design.seed}, {"levels", o.design.levels}}},
          {"model_version", kVersion}};
}

std::string value_text(const deck::Override::Value& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return deck::Override{"", v, ""}.value_text();
}

PointResult run_point(const Case& c, const DesignPoint& p, const SweepOptions& o, const std::filesystem::path& source) {
  PointResult r;
  r.index = p.index;
  for (const Factor& f : o.factors) {
    const auto ov = std::find_if(p.overrides.begin(), p.overrides.end(), [&](const auto& x) { return x.key == f.key; });
    r.values.push_back(ov == p.overrides.end() ? "nominal" : value_text(ov->value));
  }
  BenchOptions ro;
  ro.source_dir = source;
  ro.cache_dir = o.cache_dir;
  ro.figures = false;
  ro.overrides = p.overrides;
  ro.overrides.push_back(integrator_override(o));
  CaseResult cr = run_case(c, ro);
  if (!p.overrides.empty() && cr.error.empty() && cr.decks_read == 0) {
    cr.error = "the case read no deck, so the overrides (" + p.overrides.front().describe() + ") changed nothing";
  }
  r.ok = cr.error.empty();
  r.verdict = to_string(cr.status);
  r.wall_s = cr.duration_s;
  r.message = cr.error;
  if (r.ok) r.quantities = quantities_of(cr);
  return r;
}

json to_json(const PointResult& r) {
  json q = json::array();
  for (const Quantity& x : r.quantities) q.push_back({x.name, x.unit, x.value});
  return {{"index", r.index}, {"values", r.values}, {"ok", r.ok}, {"verdict", r.verdict},
          {"wall_s", r.wall_s}, {"message", r.message}, {"quantities", q}};
}

PointResult from_json(const json& j) {
  PointResult r;
  r.index = j.at("index").get<int>();
  r.values = j.at("values").get<std::vector<std::string>>();
  r.ok = j.at("ok").get<bool>();
  r.verdict = j.at("verdict").get<std::string>();
  r.wall_s = j.at("wall_s").get<double>();
  r.message = j.at("message").get<std::string>();
  for (const auto& q : j.at("quantities")) r.quantities.push_back({q.at(0).get<std::string>(), q.at(1).get<std::string>(), q.at(2).get<double>()});
  return r;
}

// The output folder: sweep.json, the journal, points.csv. Only one process writes it.
class Folder {
 public:
  Folder(const SweepOptions& o, json description) : o_(o), dir_(o.out_dir) {
    std::filesystem::create_directories(dir_);
    const auto description_file = dir_ / "sweep.json";
    if (std::filesystem::exists(description_file)) {
      json before;
      try {
        before = json::parse(read_text(description_file));
      } catch (const json::exception& e) {
        throw SweepError(description_file.string() + ": not a sweep description (" + e.what() + "); use another --out");
      }
      if (before.value("command", json()) != description.at("command")) {
        throw SweepError(dir_.string() + " holds a different sweep (" + before.value("command", json()).dump() +
                         "); this command is " + description.at("command").dump() + ": use another --out, or the same command to resume");
      }
    } else {
      io::write_file_atomically(description_file, description.dump(2) + "\n");
    }
    read_journal();
  }

  const std::map<int, PointResult>& finished() const { return finished_; }

  // Appends to the journal (one flushed line) and rewrites points.csv. Thread-safe.
  void record(const PointResult& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    {
      std::ofstream journal(dir_ / "points.jsonl", std::ios::app);
      journal << to_json(r).dump() << "\n";
      journal.flush();
      if (!journal) throw std::runtime_error("could not append to " + (dir_ / "points.jsonl").string());
    }
    finished_[r.index] = r;
    write_csv();
  }

  void write_csv() const {
    // Quantity columns: in the order of the lowest-index point that has each, so the file depends
    // only on which points are finished, not on the order they finished in.
    std::vector<std::pair<std::string, std::string>> columns;
    std::set<std::string> seen;
    for (const auto& [index, r] : finished_) {
      for (const Quantity& q : r.quantities) {
        if (seen.insert(q.name).second) columns.emplace_back(q.name, q.unit);
      }
    }
    std::ostringstream s;
    s << "index,status";
    for (const Factor& f : o_.factors) s << "," << csv_field(f.key + " [" + unit_of_key(f.key) + "]");
    for (const auto& [name, unit] : columns) s << "," << csv_field(name + " [" + unit + "]");
    s << ",verdict,wall_s,message\n";
    for (const auto& [index, r] : finished_) {
      s << index << "," << (r.ok ? "ok" : "failed");
      for (const std::string& v : r.values) s << "," << csv_field(v);
      std::map<std::string, double> by_name;
      for (const Quantity& q : r.quantities) by_name[q.name] = q.value;
      for (const auto& column : columns) {
        s << ",";
        if (auto it = by_name.find(column.first); it != by_name.end()) s << format_number(it->second, 17);  // read back by band studies
      }
      s << "," << r.verdict << "," << format_fixed(r.wall_s, 3) << ","
        << csv_field(r.message) << "\n";
    }
    io::write_file_atomically(dir_ / "points.csv", s.str());
  }

 private:
  // A torn last line (the process killed while writing it) is dropped: its point runs again.
  void read_journal() {
    std::ifstream in(dir_ / "points.jsonl");
    std::string line;
    while (std::getline(in, line)) {
      try {
        PointResult r = from_json(json::parse(line));
        finished_[r.index] = std::move(r);
      } catch (const json::exception&) {
        continue;
      }
    }
  }

  const SweepOptions& o_;
  std::filesystem::path dir_;
  std::map<int, PointResult> finished_;
  std::mutex mutex_;
};

// The points not yet finished, handed out one at a time to threads and ranks.
class Queue {
 public:
  explicit Queue(std::vector<int> todo) : todo_(std::move(todo)) {}
  std::optional<int> next() {
    const std::size_t i = next_++;
    if (i >= todo_.size()) return std::nullopt;
    return todo_[i];
  }

 private:
  std::vector<int> todo_;
  std::atomic<std::size_t> next_{0};
};

void say_progress(std::size_t done, std::size_t total, int failed) {
  std::cerr << "sweep: " << done << "/" << total << " points" << (failed ? " (" + std::to_string(failed) + " failed)" : "") << "\n";
}

}  // namespace

std::vector<Quantity> quantities_of(const CaseResult& result) {
  std::vector<Quantity> q;
  for (const CheckResult& c : result.checks) {
    if (c.has_measurement) q.push_back({c.quantity, c.unit.empty() ? "-" : c.unit, c.measured});
  }
  for (const Reported& r : result.reported) q.push_back({r.quantity, r.unit.empty() ? "-" : r.unit, r.value});
  return q;
}

std::string SweepOptions::summary() const {
  std::ostringstream s;
  s << "sweep of " << case_id << " (" << design.text() << ", " << simulation::to_string(integrator) << " integrator, " << jobs << " job"
    << (jobs == 1 ? "" : "s") << ") into " << out_dir.string() << "\n";
  for (const Factor& f : factors) s << "  vary " << f.key << " [" << unit_of_key(f.key) << "] = " << f.spec_text() << "\n";
  return s.str();
}

SweepSummary run_sweep(const CaseRegistry& registry, const SweepOptions& o, MpiWorld* world) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.out_dir.empty()) throw SweepError("--out DIR is required");
  const Case& c = find_case(registry, o.case_id);
  const std::filesystem::path source = o.source_dir.empty() ? deck::source_dir() : o.source_dir;
  SweepOptions opts = o;
  if (opts.cache_dir.empty()) opts.cache_dir = source / "build" / "cache";
  const std::vector<DesignPoint> points = make_points(o.factors, o.design);
  check_overrides(c, opts, source);
  std::filesystem::create_directories(opts.cache_dir);

  const bool root = !world || world->rank() == 0;
  if (!root) {
    // A rank other than 0 waits for rank 0's check of the folder, then computes what it is given.
    if (world->broadcast(0) != 0) return {};
    world->work([&](int index) { return to_json(run_point(c, points.at(index), opts, source)).dump(); });
    return {};
  }

  std::unique_ptr<Folder> folder;
  try {
    folder = std::make_unique<Folder>(opts, sweep_json(c, opts, source, points.size()));
  } catch (...) {
    if (world) world->broadcast(1);
    throw;
  }
  if (world) world->broadcast(0);

  SweepSummary summary;
  summary.points = static_cast<int>(points.size());
  std::vector<int> todo;
  for (const DesignPoint& p : points) {
    if (!folder->finished().count(p.index)) todo.push_back(p.index);
  }
  summary.skipped = summary.points - static_cast<int>(todo.size());
  if (summary.skipped) std::cerr << "sweep: resuming, " << summary.skipped << " of " << summary.points << " points already done\n";
  if (todo.empty()) folder->write_csv();

  Queue queue(std::move(todo));
  std::atomic<int> failed{0};
  std::atomic<std::size_t> done{static_cast<std::size_t>(summary.skipped)};
  const auto record = [&](const PointResult& r) {
    folder->record(r);
    failed += !r.ok;
    say_progress(++done, points.size(), failed);
  };
  std::atomic<int> local_running{std::max(1, o.jobs)};
  const auto worker = [&] {
    while (auto index = queue.next()) record(run_point(c, points.at(*index), opts, source));
    --local_running;
  };
  std::vector<std::thread> threads;
  const int jobs = std::max(1, o.jobs);
  if (world && world->size() > 1) {
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
    world->serve([&] { return queue.next(); }, [&](const std::string& text) { record(from_json(json::parse(text))); },
                 [&] { return local_running == 0; });
  } else {
    for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
    worker();
  }
  for (auto& t : threads) t.join();

  for (const auto& [index, r] : folder->finished()) {
    summary.results.push_back(r);
    summary.failed += !r.ok;
  }
  if (o.figures) {
    for (const harness::Figure& f : sweep_figures(o, summary.results)) {
      for (auto& file : reports::plot_figure(f, o.out_dir / "figures")) summary.figure_files.push_back(std::move(file));
    }
  }
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace railvv::harness::sweep
