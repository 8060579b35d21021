#include "runtime/interface/reference_options.hpp"

#include "runtime/support/parameters.hpp"

namespace gait {

void add_reference_options(CLI::App& app, ReferenceOptions& o) {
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

std::string resolve_reference(ReferenceOptions& o) {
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

}  // namespace gait
