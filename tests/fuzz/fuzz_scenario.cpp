// libFuzzer target: the scenario loader. Any file must load or throw tptdg::Error; a loaded one
// must then be complete (a team scenario: also a valid team game) or say what is wrong, also as
// tptdg::Error.
#include <cstdint>

#include "fuzz_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/scenario.hpp"
#include "tptdg/team/team_game.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_input(data, size, "input-scenario.yaml");
  try {
    const tptdg::Scenario scenario = tptdg::load_scenario(path);
    if (scenario.is_team()) {
      scenario.require_complete_team();
      tptdg::team::validate_team_game(tptdg::team::team_game_of(scenario));
    } else {
      scenario.require_complete();
      (void)scenario.state();
      (void)scenario.speeds();
    }
  } catch (const tptdg::Error&) {
  }
  return 0;
}
