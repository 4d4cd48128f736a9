// SPDX-License-Identifier: GPL-3.0-or-later
// tensorcal-sim: a simulated $TCS instrument on a pseudo-terminal. The first stdout line is
// the slave path; the stream starts when a reader opens it. See docs/cli.md "tensorcal-sim".
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <nlohmann/json.hpp>

#include "../cli/finite_options.h"
#include "pty_stream.h"
#include "sim_scenario.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/device_emulator.h"
#include "tensorcal/log_io.h"
#include "tensorcal/version.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
extern "C" void onSignal(int) {
    g_stop = 1;
}

void installSignals() {
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: sleeps and writes return early
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::signal(SIGPIPE, SIG_IGN);
}

std::string statsJson(const tensorcal::EmulatorCounters& c, const tensorcal::sim::PtyReport& r) {
    nlohmann::json j = {{"samples_written", r.samples_written},
                        {"samples_sent", c.samples_sent},
                        {"dropped", c.dropped},
                        {"bad_checksum", c.bad_checksum},
                        {"garbage_bursts", c.garbage_bursts},
                        {"garbage_bytes", c.garbage_bytes},
                        {"stalls", c.stalls},
                        {"hung_up", c.hung_up},
                        {"last_seq", c.last_seq},
                        {"late_samples", r.late_samples},
                        {"reader_wait_s", r.reader_wait_s},
                        {"stopped", r.message}};
    return j.dump(2) + "\n";
}

// --link replaces its path and removes it at exit: only a path that is free, or a symlink to a
// pseudo-terminal (this program's own link from an earlier run), may be taken.
bool linkPathIsFree(const std::string& path, std::string* why) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) return true;
    if (!S_ISLNK(st.st_mode)) {
        *why = path + " exists and is not a link this program made; refusing to replace it";
        return false;
    }
    char target[4096];
    const ssize_t n = ::readlink(path.c_str(), target, sizeof target - 1);
    const std::string to = n > 0 ? std::string(target, static_cast<std::size_t>(n)) : "";
    if (to.rfind("/dev/pts/", 0) != 0) {
        *why = path + " is a link to " + (to.empty() ? "?" : to) +
               ", not to a pseudo-terminal; refusing to replace it";
        return false;
    }
    return true;
}

// What is sent must be what a log may hold: the log reader's rules for every reading (a
// --target of 1e15 A m^2 gives 3.5e19 nT at the sensors). False: message printed.
bool sendable(const tensorcal::Dataset& log) {
    for (std::size_t row = 0; row < log.samples.size(); ++row)
        if (tensorcal::Status s = tensorcal::checkLogRow(log, log.samples[row], row); !s.ok()) {
            std::cerr << "tensorcal-sim: the scenario's " << s.message
                      << " (lower --target, --gradient or --noise)\n";
            return false;
        }
    return true;
}

int runSim(int argc, char** argv) {
    using namespace tensorcal;
    CLI::App app{
        "tensorcal-sim: a simulated four-sensor array streaming the $TCS protocol on a "
        "pseudo-terminal.\nPrints the pty path on the first line, waits for a reader, "
        "streams, exits at the end of the stream.\n\nExamples:\n"
        "  tensorcal-sim --scenario paper --rate 100\n"
        "  tensorcal-sim --scenario turntable --speed 10 --noise 0.1 --truth truth.json\n"
        "  tensorcal-sim --replay run.csv --speed 10 --fault checksum --fault-rate 0.01\n"
        "  tensorcal-sim --scenario random --seed 7 --fault hangup --fault-at 12.5"};
    app.set_version_flag("--version", std::string("tensorcal-sim ") + versionString());
    sim::ScenarioConfig sc;
    EmulatorOptions eo;
    sim::PtyOptions po;
    std::string fault = "none", truth_path, stats_path;
    bool no_wait = false;
    app.add_option("--scenario", sc.scenario, "paper | random | turntable")->capture_default_str();
    app.add_option("--replay", sc.replay_path, "replay a tensorcal log instead of simulating");
    app.add_option("--errors", sc.errors,
                   "sensor errors: paper | random | none (default: the "
                   "scenario's: paper for paper/turntable)");
    app.add_option("--seed", sc.seed, "random seed (errors, attitudes, noise, faults)")
        ->capture_default_str();
    app.add_option("--noise", sc.noise_nT, "Gaussian noise per component, nT")
        ->capture_default_str();
    app.add_option("--rate", sc.rate_Hz,
                   "sample rate in Hz (up to 1000); with --replay it "
                   "re-times the log")
        ->capture_default_str();
    app.add_option("--orientations", sc.orientations, "attitudes (0 = the scenario's)");
    app.add_option("--dwell", sc.dwell_s, "seconds held at each attitude (turntable: 2)");
    app.add_option("--move", sc.move_s, "turntable: seconds to move to the next attitude")
        ->capture_default_str();
    app.add_flag("--two-pass", sc.two_pass, "turntable: sensors 1 & 3 first, then 2 & 4");
    app.add_option("--gradient", sc.gradient,
                   "background gradient: g (nT/m) or gxx,gxy,gxz,gyy,gyz");
    app.add_option("--target", sc.target, "dipole target: paper | x,y,z,mx,my,mz (m, A m^2)");
    app.add_flag("--f-ref", sc.f_ref, "also send $TCF total-field lines");
    app.add_flag("--attitude", sc.attitude, "also send each sample's attitude as $TCA");
    app.add_option("--temp-ramp", sc.temp_ramp,
                   "temperature ramp START,END degC, sent as $TCT (paper, random)");
    app.add_option("--temp-drift", sc.temp_drift,
                   "offset drift of sensors 3 and 4 with temperature: K or LO,HI nT/degC");
    app.add_option("--speed", eo.speed,
                   "time factor: 1 real time, 10 faster, 0 as fast as "
                   "the reader reads")
        ->capture_default_str();
    double resolution_nT = 0.01;
    app.add_option("--resolution", resolution_nT,
                   "digitiser step in nT: readings go out rounded to it, as short numbers "
                   "(default 0.01; a --replay log is sent as written unless given; 0 = full "
                   "double precision)");
    app.add_option("--count", eo.count, "stop after N samples (0 = the whole scenario)");
    app.add_flag("--loop", eo.loop, "repeat the scenario until --count or a signal");
    app.add_option("--fault", fault, "inject: none | garbage | drop | checksum | stall | hangup")
        ->capture_default_str();
    app.add_option("--fault-rate", eo.fault_rate, "probability per sample of the fault");
    app.add_option("--fault-at", eo.fault_at_s, "one fault at this stream time (s)");
    app.add_option("--stall", eo.stall_s, "length of a stall, s")->capture_default_str();
    app.add_option("--truth", truth_path, "write the simulator's true correction (JSON)");
    app.add_option("--stats", stats_path,
                   "write counters (samples written, faults) as JSON at exit");
    app.add_option("--link", po.link_path, "also make this symlink to the pty slave");
    app.add_flag("--no-wait", no_wait, "stream at once, even with nobody reading");
    app.add_option("--reader-timeout", po.reader_timeout_s,
                   "give up when no reader opens the "
                   "port within this many seconds");
    app.add_flag("--linger", po.linger, "keep the port open after the stream until a signal");
    tensorcal::cli::requireFiniteFloats(app);  // nan and inf are no option's value (exit 1)
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 1;
    }
    po.wait_for_reader = !no_wait;
    if (std::string why; !po.link_path.empty() && !linkPathIsFree(po.link_path, &why)) {
        std::cerr << "tensorcal-sim: --link: " << why << "\n";
        return 1;
    }
    if (Status s = checkOutputPaths({truth_path, stats_path}, {sc.replay_path}); !s.ok()) {
        std::cerr << "tensorcal-sim: " << s.message << "\n";
        return 1;
    }
    if (!parseFaultKind(fault, &eo.fault)) {
        std::cerr << "tensorcal-sim: --fault must be none, garbage, drop, checksum, stall or "
                     "hangup (got '"
                  << fault << "')\n";
        return 1;
    }
    if (!sc.replay_path.empty() && app.count("--rate") == 0) sc.rate_Hz = 10.0;
    eo.rate_Hz = !sc.replay_path.empty() && app.count("--rate") ? sc.rate_Hz : 0.0;
    eo.seed = sc.seed;
    eo.resolution_nT = !sc.replay_path.empty() && !app.count("--resolution") ? 0.0 : resolution_nT;
    std::string why;
    if (!eo.isValid(&why)) {
        std::cerr << "tensorcal-sim: " << why << "\n";
        return 1;
    }
    sim::ScenarioData data = sim::buildScenario(sc);
    if (!data.status.ok()) {
        std::cerr << "tensorcal-sim: " << data.status.message << "\n";
        // A replayed log's content is bad input; anything else is an option's value.
        return sc.replay_path.empty() ? 1 : 2;
    }
    if (!sendable(data.log)) return sc.replay_path.empty() ? 1 : 2;
    eo.sensors = data.log.geometry.sensorCount();
    if (!truth_path.empty()) {
        if (!data.truth) {
            std::cerr << "tensorcal-sim: --truth needs a simulated scenario (a replay has no "
                         "known truth)\n";
            return 1;
        }
        CalibrationProvenance info;
        info.geometry = data.log.geometry;
        info.seed = sc.seed;
        const Status st =
            writeCalibrationFile(truth_path, makeTruthCalibrationFile(*data.truth, info));
        if (!st.ok()) {
            std::cerr << "tensorcal-sim: " << truth_path << ": " << st.message << "\n";
            return 2;
        }
    }
    installSignals();
    DeviceEmulator emulator(std::move(data.log), eo);
    const sim::PtyReport report = sim::runPty(emulator, po, &g_stop);
    const EmulatorCounters& c = emulator.counters();
    std::fprintf(stderr,
                 "tensorcal-sim: %s: %llu samples written (%llu dropped, %llu bad checksum, "
                 "%llu garbage bursts, %llu stalls, %llu late)\n",
                 report.message.c_str(), static_cast<unsigned long long>(report.samples_written),
                 static_cast<unsigned long long>(c.dropped),
                 static_cast<unsigned long long>(c.bad_checksum),
                 static_cast<unsigned long long>(c.garbage_bursts),
                 static_cast<unsigned long long>(c.stalls),
                 static_cast<unsigned long long>(report.late_samples));
    if (!stats_path.empty()) {
        const Status st = writeFileAtomically(stats_path, statsJson(c, report));
        if (!st.ok()) std::cerr << "tensorcal-sim: " << stats_path << ": " << st.message << "\n";
    }
    return report.exit_code;
}

}  // namespace

// The last resort: no exception leaves main.
int main(int argc, char** argv) {
    try {
        return runSim(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "tensorcal-sim: internal error: " << e.what() << "\n";
    } catch (...) {
        std::cerr << "tensorcal-sim: internal error (unknown exception)\n";
    }
    return 1;
}
