# The tracking search against an amputee's record pair (search_gait --reference DIR/CODE;
# runtime/walker/gait_search.hpp): the weights of the prosthetic side's terms, added to the cost of
# gait_search.yaml (whose weights still apply) when the reference is a pair. Each term is
# normalised by its bound in gait_quality_amputee.yaml.
weight_prosthetic_thigh:       {value: 1.0, unit: "1", note: "times the prosthetic thigh's RMS vs the prosthetic side / target_prosthetic_thigh_rms"}
weight_prosthetic_knee:        {value: 1.0, unit: "1", note: "times the prosthetic knee's RMS vs the prosthetic side / target_prosthetic_knee_rms"}
weight_prosthetic_knee_stance: {value: 1.0, unit: "1", note: "per degree of the prosthetic knee's stance maximum above target_prosthetic_knee_stance_max"}
