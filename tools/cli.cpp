#include "tools/cli.h"

#include <exception>
#include <map>
#include <string>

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
  try {
    p.run(out);
    return 0;
  } catch (const std::exception& e) {
    err << "aerobullet " << p.subcommand << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace tools
