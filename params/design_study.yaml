# The prosthesis design study (build/apps/tune_prosthesis, runtime/design/design_study.hpp): its
# multi-objective search (pagmo's NSGA-II), how each design's gait is found, and the constraints a
# recommended design must meet.
population:             {value: 20,     unit: "1", note: "NSGA-II population per generation (a multiple of 4, at least 8); --designs is a multiple of it"}
crossover_probability:  {value: 0.95,   unit: "1", note: "NSGA-II's simulated binary crossover probability (pagmo's default)"}
crossover_distribution: {value: 10,     unit: "1", note: "its distribution index eta_c (pagmo's default)"}
mutation_distribution:  {value: 20,     unit: "1", note: "polynomial mutation's distribution index eta_m (pagmo's default; probability 1/n)"}
settle_iterates:        {value: 3,      unit: "1", note: "iterates of the stride map from the nearest evaluated design's fixed point before the refinement"}
walk_in_iterates:       {value: 12,     unit: "1", note: "the fallback when that fails: iterates from the current setting's gait (the person's first strides on the new setting), then the refinement"}
walk_strides:           {value: 20,     unit: "1", note: "strides of the continuous walk from the fixed point; the objectives are measured on its last healthy cycle"}
refine_iterations:      {value: 10,     unit: "1", note: "Levenberg-Marquardt iterations of each design's refinement (with the monodromy as its Jacobian a gait that exists converges in 2 to 4)"}
chord_refinement:       {value: 1,      unit: "1", note: "1: each refinement takes the monodromy at its start as its Jacobian for every iteration (the chord method: one monodromy instead of one per iteration; the fixed point and its multipliers are judged as without it); 0: a new one per iteration"}
residual_max:           {value: 1.0e-8, unit: "1", note: "constraint, periodic: the refined |S (F(s) - s)| below this"}
largest_modulus_max:    {value: 0.8,    unit: "1", note: "constraint, stable with a margin: every Floquet multiplier's modulus at most this"}
speed_tolerance:        {value: 0.05,   unit: "1", note: "constraint: the walk's mean speed within this fraction of the subject's"}
infeasible_objective:   {value: 1.0e7,  unit: "1", note: "what NSGA-II sees as every objective of an infeasible design: this times (1 + its constraint violation), above any feasible value, so that feasible designs dominate and the less violated infeasible ones rank first"}
