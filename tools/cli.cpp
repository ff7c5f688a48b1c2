#include "tools/cli.h"

#include <exception>
#include <map>
#include <string>

#include "tools/commands.h"
#include "tools/interrupt.h"

namespace tools {

CliParse parse_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"aerobullet: aircraft aerodynamics and flight control for Bullet"};
  app.require_subcommand(1);
  std::map<std::string, Command> commands;
  commands["atmosphere"] = add_atmosphere_command(app);
  commands["trim"] = add_trim_command(app);
  commands["linearize"] = add_linearize_command(app);
  commands["modes"] = add_modes_command(app);
  commands["rootlocus"] = add_rootlocus_command(app);
  commands["lqr"] = add_lqr_command(app);
  commands["simulate"] = add_simulate_command(app);
  commands["crosscheck"] = add_crosscheck_command(app);
  commands["demo"] = add_demo_command(app);
  commands["upset-study"] = add_upset_study_command(app);
  commands["render"] = add_render_command(app);
  commands["vision-sweep"] = add_vision_sweep_command(app);
  CliParse p;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return p;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return p;
  } catch (const CLI::ParseError& e) {
    err << "aerobullet: " << e.what() << "\n";
    p.status = e.get_exit_code() == 0 ? 2 : e.get_exit_code();
    return p;
  }
  for (auto& [name, run] : commands) {
    if (!app.got_subcommand(name)) continue;
    p.subcommand = name;
    p.run = std::move(run);
    return p;
  }
  err << "aerobullet: no subcommand\n";
  p.status = 2;
  return p;
}

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CliParse p = parse_cli(argc, argv, out, err);
  if (!p.run) return p.status;
  const std::string& name = p.subcommand;
  try {
    p.run(out);
    // A signal during a command with no loop to stop (trim, modes, ...): it
    // finished and wrote what it writes, whole; the status still says so.
    throw_if_interrupted("the command had finished, its outputs are complete");
    return 0;
  } catch (const Interrupted& e) {
    err << "aerobullet " << name << ": " << e.what() << "\n";
    return 128 + e.signal_number();
  } catch (const std::exception& e) {
    if (interrupt_requested()) {  // a failure the signal caused (e.g. gnuplot killed by the same Ctrl-C)
      err << "aerobullet " << name << ": " << Interrupted(interrupt_signal(), e.what()).what() << "\n";
      return 128 + interrupt_signal();
    }
    err << "aerobullet " << name << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace tools
