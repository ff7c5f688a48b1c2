#pragma once
// Subcommands of the aerobullet CLI. Each registers itself on the app and
// returns the callback that runs it (writing to out; throwing
// std::exception with a one-line reason on failure).
#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace tools {

using Command = std::function<void(std::ostream& out)>;

Command add_atmosphere_command(CLI::App& app);
Command add_trim_command(CLI::App& app);
Command add_linearize_command(CLI::App& app);
Command add_modes_command(CLI::App& app);
Command add_rootlocus_command(CLI::App& app);
Command add_lqr_command(CLI::App& app);
Command add_simulate_command(CLI::App& app);
Command add_crosscheck_command(CLI::App& app);
Command add_demo_command(CLI::App& app);
Command add_upset_study_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_vision_sweep_command(CLI::App& app);

}  // namespace tools
