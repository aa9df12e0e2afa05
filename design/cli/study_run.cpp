#include "cli/study_run.hpp"

#include "cli/interrupt.hpp"

namespace truckopt {

StudyRun::StudyRun(const Study& s, const std::string& command, const StudyArgs& a)
    : problem(make_curving_problem(s.setup, s.constrained)),
      spread(*problem, s.setup->threads),
      dir(a.out, command, a.resume ? FolderUse::resume : FolderUse::fresh),
      db(open_evaluations(dir.path(), a.resume, s.identity)),
      cached(spread, db) {
  resume_on_interrupt(resume_command(command, a, dir.path()));
  for (const Scenario& sc : s.setup->scenarios) scenario_names.push_back(sc.name);
}

}  // namespace truckopt
