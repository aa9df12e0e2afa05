// The identity of a design study: everything that decides a design's fitness, as canonical
// text in named parts, so that evaluations.db can hold it and a resume can refuse a
// database written for another study, naming the part that changed.
//
// Parts, in order: "base case" (the resolved base case as the evaluator runs it, car
// included), "scenarios" (their names and weights, in order), one "scenario 'NAME'" each
// (its resolved case and a digest of its contact table's numbers), "design space" (names,
// paths, bounds in SI to 17 digits, scales) and "objective" (metric, aggregate, KS rho,
// target speed, penalty weights, L/V limit, constrained or penalised, trade-off
// objectives, failure value, critical-speed options). Not part of it, because no fitness
// depends on them: the study's name, thread counts, the output folder, the solver's
// algorithm, budget and seed and the Pareto algorithm's settings (a fitness is a pure
// function of the design; the solver only chooses which designs to ask for).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "curving_problem.hpp"
#include "input/case.hpp"

namespace truckopt {

// (part name, canonical text) in a fixed order.
using StudyIdentity = std::vector<std::pair<std::string, std::string>>;

// A scenario's canonical text: its weight, its case resolved (case_writer.hpp) and a digest
// of its contact table.
std::string canonical_scenario(const Scenario& s, const CurveEntryCase& c);

// The identity of a study of `setup` whose base case resolves to `base` and whose
// scenarios' canonical texts are `scenarios` (in setup.scenarios' order).
StudyIdentity study_identity(const CurvingProblemSetup& setup, bool constrained, const CurveEntryCase& base,
                             const std::vector<std::string>& scenarios);

// 64-bit FNV-1a of `text`, as 16 hexadecimal digits: a short name for a part.
std::string identity_digest(const std::string& text);

}  // namespace truckopt
