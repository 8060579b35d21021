// The command-line options that choose the measured record a gait is compared with (the
// gait-quality report, runtime/walker/gait_quality.hpp) and the person whose body the model takes
// (runtime/walker/subject_body.hpp), shared by the apps that produce gaits (walk, find_gait,
// search_gait).
//
//   --subject FILE            the person: the body is scaled from its height and body_mass, and it is
//                             the reference record's subject file unless the reference names its own
//                             (--reference-subject, or a record pair's own subject files)
//   --reference DIR/CODE      an amputee's record pair (DIR/CODE.csv and DIR/CODE_sound.csv with their
//                             events and subject files); the person defaults to DIR/CODE.subject.yaml
//   --reference-subject FILE  the reference record's subject file only (body_mass, belt_speed)
//   --default-body            the descriptions' default body, also with --reference
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include "runtime/walker/gait_quality.hpp"
#include "runtime/walker/subject_body.hpp"

namespace gait {

struct ReferenceOptions {
  MeasuredGaitSources reference;
  std::string subject;            // --subject: the person
  std::string reference_subject;  // --reference-subject
  bool default_body = false;      // --default-body
  CLI::Option *data = nullptr, *events = nullptr, *forces = nullptr;
};

void add_reference_options(CLI::App& app, ReferenceOptions& o);

// After parsing: the reference's files, and the subject file of the person (empty: the default
// body). ParameterError for contradicting options.
std::string resolve_reference(ReferenceOptions& o);

}  // namespace gait
