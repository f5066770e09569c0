// `polycube run`: the whole pipeline from a surface file to a hex mesh, every stage's output
// and report.json.
#pragma once

namespace polycube_cli
{

/// argv[1] is "run". Returns the exit status: 0 when the hex mesh passes the quality gates, 3
/// when it is written but fails one, 1 on errors, 2 on usage errors.
int RunPipelineCommand(int argc, char** argv);

} // namespace polycube_cli
