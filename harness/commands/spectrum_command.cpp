// `railvv spectrum SIGNALS.csv --channel NAME --out DIR`: the third-octave band levels (IEC 61260
// base 10) and the Welch PSD of one channel of a signals file (railvv simulate's signals.csv),
// written as DIR/NAME_third_octave.csv (band_Hz, centre_Hz, level_dB) and DIR/NAME_psd.csv
// (f_Hz, psd_<unit>2_per_Hz), with a bar figure of the band levels.
//
// Levels are in dB re a reference chosen by the channel's unit (its name's last '_' suffix) as
// in the paper's figures: forces re 1 kN, displacements re 1 um; --reference overrides it.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "harness/commands.hpp"
#include "harness/exit_codes.hpp"
#include "model/io/atomic_file.hpp"
#include "model/signal/spectrum.hpp"
#include "model/signal/third_octave.hpp"
#include "model/simulation/signals.hpp"
#include "reports/plot.hpp"

namespace railvv::harness {

namespace {

struct SpectrumArgs {
  std::string signals;
  std::string channel;
  std::string out;
  double from_s = 0.0;
  double f_min_Hz = 20.0;
  double f_max_Hz = 5000.0;
  std::optional<double> reference;
  std::size_t segment = 4096;
};

std::string unit_of(const std::string& channel) { return channel.substr(channel.rfind('_') + 1); }

// The paper's references: forces re 1 kN (Figs 8-9), roughness and displacements re 1 um.
double default_reference(const std::string& unit) {
  if (unit == "N") return 1e3;
  if (unit == "m") return 1e-6;
  return 1.0;
}

void run_spectrum(const SpectrumArgs& a) {
  const simulation::Signals s = simulation::Signals::read_csv(a.signals);
  if (!s.has(a.channel)) {
    std::string names;
    for (const auto& n : s.names()) names += (names.empty() ? "" : ", ") + n;
    throw UsageError("--channel '" + a.channel + "': " + a.signals + " has no such channel; channels: " + names);
  }
  std::vector<double> x;
  for (std::size_t i = 0; i < s.samples(); ++i) {
    if (s.time_s()[i] >= a.from_s) x.push_back(s[a.channel][i]);
  }
  if (x.size() < 2) throw UsageError("--from-s " + std::to_string(a.from_s) + " leaves fewer than two samples");
  const double fs = s.sample_rate_Hz();
  const std::string unit = unit_of(a.channel);
  const double reference = a.reference.value_or(default_reference(unit));
  const std::filesystem::path out(a.out);
  std::filesystem::create_directories(out);

  // Bands narrower than the record's frequency resolution 1/T hold no periodogram bin: left out.
  const double resolution_Hz = fs / static_cast<double>(x.size());
  std::vector<signal::ThirdOctaveBand> bands;
  for (const auto& b : signal::third_octave_bands(a.f_min_Hz, std::min(a.f_max_Hz, 0.5 * fs))) {
    if (b.upper - b.lower >= resolution_Hz) bands.push_back(b);
  }
  if (bands.empty()) throw UsageError("no third-octave band in [--f-min-Hz, --f-max-Hz] is wider than the record's resolution " + std::to_string(resolution_Hz) + " Hz");
  const auto ms = signal::band_mean_square(x, fs, bands);
  io::AtomicFile bands_file(out / (a.channel + "_third_octave.csv"));
  std::ostream& bands_csv = bands_file.stream();
  bands_csv << "band_Hz,centre_Hz,level_dB\n";
  Figure fig;
  fig.name = a.channel + "_third_octave";
  fig.title = "Third-octave band levels of " + a.channel;
  fig.x_label = "band centre [Hz]";
  fig.y_label = "level [dB re " + std::to_string(reference) + " " + unit + "]";
  fig.axes = Figure::Axes::log_x;
  Series bars{a.channel, {}, {}, Series::Style::bars};
  for (std::size_t k = 0; k < bands.size(); ++k) {
    if (!(ms[k] > 0.0)) continue;  // an exactly silent band has no level in dB
    const double level = signal::level_dB(ms[k], reference);
    bands_csv << bands[k].nominal() << "," << bands[k].centre << "," << level << "\n";
    bars.x.push_back(bands[k].centre);
    bars.y.push_back(level);
  }
  bands_file.commit();
  fig.series.push_back(std::move(bars));
  reports::plot_figure(fig, out);

  const auto psd = signal::welch_psd(x, fs, std::min(a.segment, x.size()));
  io::AtomicFile psd_file(out / (a.channel + "_psd.csv"));
  std::ostream& psd_csv = psd_file.stream();
  psd_csv << "f_Hz,psd_" << unit << "2_per_Hz\n";
  for (std::size_t k = 0; k < psd.frequency.size(); ++k) psd_csv << psd.frequency[k] << "," << psd.density[k] << "\n";
  psd_file.commit();
  std::cout << "wrote " << (out / (a.channel + "_third_octave.csv")).string() << " and " << (out / (a.channel + "_psd.csv")).string()
            << " (" << x.size() << " samples at " << fs << " Hz, resolution " << resolution_Hz << " Hz: bands from "
            << bands.front().nominal() << " Hz; dB re " << reference << " " << unit << ")\n";
}

}  // namespace

void add_spectrum_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("spectrum", "Third-octave band levels and Welch PSD of one channel of a signals file");
  auto a = std::make_shared<SpectrumArgs>();
  cmd->add_option("signals", a->signals, "Signals CSV (railvv simulate's signals.csv)")->required();
  cmd->add_option("--channel", a->channel, "Channel, e.g. outer_vertical_N")->required();
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->add_option("--from-s", a->from_s, "Analyse from this time on (s), e.g. past the start")->check(CLI::NonNegativeNumber);
  cmd->add_option("--f-min-Hz", a->f_min_Hz, "Lowest band centre (Hz)")->check(CLI::PositiveNumber);
  cmd->add_option("--f-max-Hz", a->f_max_Hz, "Highest band centre (Hz, at most Nyquist)")->check(CLI::PositiveNumber);
  cmd->add_option("--reference", a->reference, "dB reference in the channel's unit (default 1 kN for N, 1 um for m, else 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--segment", a->segment, "Welch segment length in samples (50 % overlap, Hann)")->check(CLI::Range(16, 1 << 20));
  cmd->callback([a] { run_spectrum(*a); });
}

}  // namespace railvv::harness
