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

#include <memory>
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

inline void add_reference_options(CLI::App& app, ReferenceOptions& o) {
  o.data = app.add_option("--data", o.reference.kinematics, "measured gait record the gait-quality report compares with (default: the bundled one)");
  o.events = app.add_option("--events", o.reference.events, "its gait events file");
  o.forces = app.add_option("--forces", o.reference.forces, "its force-plate file with grf_y [N] (empty: no force comparison)");
  app.add_option("--reference", o.reference.pair,
                 "an amputee's record pair DIR/CODE (DIR/CODE.csv, CODE_events.csv, CODE.subject.yaml: the prosthetic side; "
                 "DIR/CODE_sound.*: the sound side): each leg compared from its own heel strike with its side; the person "
                 "defaults to DIR/CODE.subject.yaml");
  app.add_option("--subject", o.subject,
                 "the person (height [m], body_mass [kg] with the prosthesis): the body is scaled from it by Winter's table "
                 "(params/anthropometry.yaml), and it is the reference record's subject file unless the reference names its own");
  app.add_option("--reference-subject", o.reference_subject,
                 "the reference record's subject file only (body_mass, belt_speed; default: --subject, else <data stem>.subject.yaml)");
  app.add_flag("--default-body", o.default_body,
               "the descriptions' default body (MODEL.md 'Body parameters') also with --reference, e.g. the default gait "
               "against an amputee's record pair");
  app.add_option("--events-method,--event-method", o.reference.event_method,
                 "events method that delimits the measured cycle (the spelling of prosthesis_sim, fit_knee, period_sweep)");
  app.add_option("--cycle", o.reference.cycle, "measured cycle number (1-based)");
}

// After parsing: the reference's files, and the subject file of the person (empty: the default
// body). ParameterError for contradicting options.
inline std::string resolve_reference(ReferenceOptions& o) {
  if (o.default_body && !o.subject.empty()) throw ParameterError("give --subject or --default-body, not both");
  if (!o.reference.pair.empty()) {
    if (o.data->count() || o.events->count() || o.forces->count() || !o.reference_subject.empty())
      throw ParameterError("--reference " + o.reference.pair +
                           " names its own record, events and subject files: give it without --data, --events, --forces and "
                           "--reference-subject");
    if (o.default_body) return "";
    return o.subject.empty() ? o.reference.pair + ".subject.yaml" : o.subject;
  }
  o.reference.subject = !o.reference_subject.empty() ? o.reference_subject : o.subject;
  return o.subject;
}

// The body of the person of `subject_file` on the prosthesis `prosthesis_model`; null without one.
inline std::shared_ptr<const SubjectBody> subject_body_option(const std::string& subject_file, const std::string& prosthesis_model,
                                                              const std::string& params_dir) {
  if (subject_file.empty()) return nullptr;
  return std::make_shared<const SubjectBody>(load_subject_body(subject_file, prosthesis_model, params_dir));
}

}  // namespace gait
