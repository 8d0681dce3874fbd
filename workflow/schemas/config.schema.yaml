$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  The pipeline's one config. Paper units with the unit in the key's name (mm, cm, degree, cm/s);
  the library converts to SI. Unknown keys are errors.
type: object
additionalProperties: false
required: [seed, batch_size, beds, engines, campaigns, traces, fit, figures]

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  positive_list:
    type: array
    minItems: 1
    uniqueItems: true
    items: {$ref: "#/$defs/positive"}
  angle_list:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
  name: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_]*$"}

properties:
  seed: {type: integer, minimum: 0, description: global seed of every batch's SeedSequence}
  batch_size: {type: integer, minimum: 1, description: "balls per simulation batch: one seed each, the draw's unit"}
  batches_per_job: {type: integer, minimum: 1, default: 1,
                    description: "consecutive batches one simulation job runs into one file (never changes a ball)"}

  beds:
    type: object
    minProperties: 1
    propertyNames: {$ref: "#/$defs/name"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [length_cm, width_cm, r_min_mm, r_max_mm, fraction, seed]
      properties:
        length_cm: {$ref: "#/$defs/positive"}
        width_cm: {$ref: "#/$defs/positive"}
        r_min_mm: {$ref: "#/$defs/positive"}
        r_max_mm: {$ref: "#/$defs/positive"}
        fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.84}
        height_jitter_mm: {type: number, minimum: 0, default: 0.0, description: "grains sink by U(0, this)"}
        second_layer_fraction: {type: number, minimum: 0, maximum: 0.3, default: 0.0,
                                description: "projected area share of grains resting in pockets of the base layer"}
        barrier_balls: {type: integer, minimum: 1, default: 20,
                        description: "balls side by side on the experiment's barrier: a dem3d ball's bed is wider than this many of it"}
        holes_per_cm2: {type: number, minimum: 0, maximum: 25, default: 0.0,
                        description: "Poisson density of holes: base grains with centres inside one are removed (0: none)"}
        hole_radius_mm: {type: number, exclusiveMinimum: 0, description: "the holes' radius (needed when holes_per_cm2 > 0)"}
        hole_radius_spread_mm: {type: number, minimum: 0, default: 0.0,
                                description: "hole radii uniform in hole_radius_mm ± this"}
        seed: {type: integer, minimum: 0}
        contact:
          type: object
          additionalProperties: false
          description: "this bed's material: overrides engines.<engine> for balls on it"
          properties:
            e_n: {type: number, exclusiveMinimum: 0, maximum: 1}
            mu: {type: number, minimum: 0}
            t_c_s: {type: number, exclusiveMinimum: 0, description: "contact time on this bed (the adhesive's compliance)"}
            mu_roll: {type: number, minimum: 0, maximum: 1}
            roll_lever: {enum: [ball, reduced]}
            roll_spring: {enum: [ai2011, epsd2]}
            roll_stiffness: {type: number, exclusiveMinimum: 0}

  engines:
    type: object
    additionalProperties: false
    minProperties: 1
    properties:
      dem3d:
        type: object
        additionalProperties: false
        required: [e_n, mu, t_c_s, dt_per_t_c, contact_law, clip_normal_force, v_stop_cm_s, t_rest_s, t_max_s]
        properties:
          e_n: {type: number, exclusiveMinimum: 0, maximum: 1}
          mu: {type: number, minimum: 0}
          t_c_s: {$ref: "#/$defs/positive"}
          dt_per_t_c: {type: number, exclusiveMinimum: 0, maximum: 0.05, description: "dt = t_c × this (≤ 1/20)"}
          contact_law: {enum: [linear, hertz]}
          clip_normal_force: {type: boolean}
          v_stop_cm_s: {$ref: "#/$defs/positive"}
          t_rest_s: {$ref: "#/$defs/positive"}
          t_max_s: {$ref: "#/$defs/positive"}
          t_hold_s: {type: number, minimum: 0, default: 0.0,
                     description: "with mu_roll > 0: a ball this long at rest on unmobilised springs is trapped (0 = off)"}
          g_m_s2: {type: number, minimum: 0, default: 9.81}
          density_kg_m3: {$ref: "#/$defs/positive", default: 7850}
          mu_roll: {type: number, minimum: 0, maximum: 1, default: 0.0,
                    description: "EPSD rolling resistance: torque cap mu_roll * lever * F_n; 0 = off"}
          roll_lever: {enum: [ball, reduced], default: ball,
                       description: "lever arm: the ball's radius R, or the pair's reduced radius R r/(R + r)"}
          roll_damping: {type: number, minimum: 0, maximum: 1, default: 0.3,
                         description: "damping ratio of the rolling spring below its cap"}
          roll_spring: {enum: [ai2011, epsd2], default: ai2011,
                        description: "rolling stiffness: ai2011 (2.25 mu_roll^2 lever^2 k_n, dashpot) or epsd2 (k_t lever^2, no dashpot)"}
          roll_stiffness: {type: number, exclusiveMinimum: 0, default: 1.0,
                           description: "a factor on the convention's rolling stiffness"}
          batch_size: {type: integer, minimum: 1, description: "balls per batch for this engine"}
          batches_per_job: {type: integer, minimum: 1, description: "batches per simulation job for this engine"}
          ledger_every: {type: integer, minimum: 0, default: 0,
                         description: "balls 0, k, 2k, ... of every batch keep the energy ledger (k; 0: none)"}
      bds2d:
        type: object
        additionalProperties: false
        required: [e_n, mu]
        properties:
          e_n: {type: number, exclusiveMinimum: 0, maximum: 1}
          mu: {type: number, minimum: 0}
          g_m_s2: {type: number, minimum: 0, default: 9.81}
          line_per_ball: {type: boolean, default: true}
          batch_size: {type: integer, minimum: 1, description: "balls per batch for this engine"}
          batches_per_job: {type: integer, minimum: 1, description: "batches per simulation job for this engine"}

  campaigns:
    type: object
    minProperties: 1
    propertyNames: {$ref: "#/$defs/name"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [engine, bed, D_mm, theta_deg, n_balls]
      oneOf:
        - required: [Xi_cm]
        - required: [V_i_cm_s]
      properties:
        engine: {type: string}
        bed: {type: string}
        D_mm: {$ref: "#/$defs/positive_list"}
        theta_deg: {$ref: "#/$defs/angle_list"}
        Xi_cm: {$ref: "#/$defs/positive_list"}
        V_i_cm_s: {$ref: "#/$defs/positive_list"}
        n_balls: {type: integer, minimum: 1}
        ledger: {type: boolean, default: false,
                 description: "dem3d: each ball's energy ledger and flight statistics in its batch (slower contact steps);
                   a batch shared with other campaigns carries it for them too"}

  traces:
    type: object
    propertyNames: {$ref: "#/$defs/name"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [engine, bed, D_mm, theta_deg, V_i_cm_s, t_max_s, sample_dt_s]
      properties:
        engine: {const: dem3d}
        bed: {type: string}
        D_mm: {$ref: "#/$defs/positive"}
        theta_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
        V_i_cm_s: {$ref: "#/$defs/positive_list"}
        t_max_s: {$ref: "#/$defs/positive"}
        sample_dt_s: {$ref: "#/$defs/positive"}

  fit:
    type: object
    additionalProperties: false
    required: [n_boot, seed]
    properties:
      L0_mm: {oneOf: [{type: number, minimum: 0}, {const: auto}], default: auto}
      phenom_V_min: {enum: [free, bounded], default: free,
                     description: "Table I's V_min: free (a negative one is flagged) or held at >= 0"}
      n_boot: {type: integer, minimum: 0}
      seed: {type: integer, minimum: 0}

  figures:
    type: object
    propertyNames:
      enum: [fig01, fig02, fig03, fig04, fig05, fig06, fig07, fig08, fig09, fig10, fig11, fig12, table1, energy_ledger,
             single_runs]
    additionalProperties:
      type: object
      additionalProperties: false
      properties:
        campaign: {type: string}
        traces: {type: string}
        extra_traces: {type: array, items: {type: string}, description: "more trace sets drawn beside traces' (single_runs)"}
        bed: {type: string, description: "the bed drawn under the traces (single_runs)"}
        bins: {type: integer, minimum: 2}

  calibration:
    type: object
    additionalProperties: false
    description: >
      The calibration stage (`snakemake calibrate`, not part of the default run): the parameters searched,
      the targets and their scales, the loss and the measurement protocol, all fixed before the search.
    required: [bed, seed, missing_penalty, searches, metrics]
    properties:
      bed: {type: string, description: "the bed every condition runs on; roughness variants edit its geometry"}
      seed: {type: integer, minimum: 0, description: "the balls' draws, the same for every candidate"}
      n_boot: {type: integer, minimum: 0, default: 100, description: "bootstrap replicates of alpha (CI of theta_T)"}
      missing_penalty: {$ref: "#/$defs/positive", description: "loss term of a metric that cannot be measured"}
      gauss_newton:
        type: object
        additionalProperties: false
        required: [iterations, targets, parameters]
        description: "the calibration: iterated Gauss-Newton steps on sensitivity maps (incline.calibration.gauss_newton)"
        properties:
          output_dir: {type: string, default: results/calibration/gauss_newton}
          iterations: {type: integer, minimum: 1, maximum: 10}
          min_gain: {type: number, minimum: 0, default: 1.0}
          missing_penalty: {$ref: "#/$defs/positive", default: 100}
          draws:
            type: array
            items: {type: integer, minimum: 0}
            uniqueItems: true
            description: "bed seeds mapped beside the first centre: the targets' spread over draws enters every step's sigma"
          band_rows:
            type: array
            items: {type: string}
          n_balls:
            type: object
            description: "row -> balls per condition in every map of the search, where more than sensitivity.metrics' count"
            additionalProperties: {type: integer, minimum: 1}
          targets:
            type: object
            minProperties: 1
            additionalProperties:
              type: object
              additionalProperties: false
              required: [target, sigma]
              properties:
                target: {type: number}
                sigma: {$ref: "#/$defs/positive"}
                log: {type: boolean, default: false}
          parameters:
            type: object
            minProperties: 1
            maxProperties: 5
            additionalProperties:
              type: array
              minItems: 2
              maxItems: 2
              items: {type: [number, "null"]}
      roughness:
        type: object
        propertyNames: {$ref: "#/$defs/name"}
        description: "named overrides of beds.<bed>: the grains' geometry"
        additionalProperties:
          type: object
          minProperties: 1
          additionalProperties: false
          properties:
            length_cm: {$ref: "#/$defs/positive"}
            width_cm: {$ref: "#/$defs/positive"}
            r_min_mm: {$ref: "#/$defs/positive"}
            r_max_mm: {$ref: "#/$defs/positive"}
            fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.84}
            height_jitter_mm: {type: number, minimum: 0}
            second_layer_fraction: {type: number, minimum: 0, maximum: 0.3}
            seed: {type: integer, minimum: 0}
      searches:
        type: object
        minProperties: 1
        propertyNames: {$ref: "#/$defs/name"}
        description: "factorial grids: every roughness variant × every combination of the paths' values"
        additionalProperties:
          type: object
          additionalProperties: false
          required: [grid]
          properties:
            roughness:
              type: array
              minItems: 1
              uniqueItems: true
              items: {type: string}
            grid:
              type: object
              minProperties: 1
              propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)+$"}
              description: "dotted config path -> the values searched"
              additionalProperties:
                type: array
                minItems: 1
                uniqueItems: true
                items: {type: [number, string, boolean]}
      metrics:
        type: object
        minProperties: 1
        additionalProperties: false
        description: "the loss: sum over these of ((ours - target)/sigma)^2; all else of the paper is validation"
        properties:
          theta_T:
            type: object
            additionalProperties: false
            required: [target_deg, sigma_deg, D_mm, theta_deg, Xi_cm, n_balls]
            properties:
              target_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
              sigma_deg: {$ref: "#/$defs/positive"}
              D_mm: {$ref: "#/$defs/positive"}
              theta_deg: {allOf: [{$ref: "#/$defs/angle_list"}, {minItems: 3}]}
              Xi_cm: {$ref: "#/$defs/positive"}
              n_balls: {type: integer, minimum: 1}
          theta_AB:
            type: object
            additionalProperties: false
            required: [target_deg, sigma_deg, D_mm, theta_deg, Xi_cm, n_balls]
            properties:
              target_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
              sigma_deg: {$ref: "#/$defs/positive"}
              D_mm: {$ref: "#/$defs/positive"}
              theta_deg: {allOf: [{$ref: "#/$defs/angle_list"}, {minItems: 3}],
                          description: "theta_AB is where L* = A/(theta_AB - theta) diverges: three angles at least"}
              Xi_cm: {$ref: "#/$defs/positive"}
              n_balls: {type: integer, minimum: 1}
          K:
            type: object
            additionalProperties: false
            required: [target_m_s2, sigma_factor, D_mm, theta_deg, Xi_cm, n_balls]
            properties:
              target_m_s2: {$ref: "#/$defs/positive"}
              sigma_factor: {type: number, exclusiveMinimum: 1, description: "scored on ln K: sigma = ln(this)"}
              D_mm: {$ref: "#/$defs/positive"}
              theta_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
              Xi_cm: {allOf: [{$ref: "#/$defs/positive_list"}, {minItems: 2}]}
              n_balls: {type: integer, minimum: 1}
              min_trapped_fraction: {type: number, minimum: 0, maximum: 1, default: 0.9,
                                     description: "a run-up with fewer balls trapped is left out of K"}

  sensitivity:
    type: object
    additionalProperties: false
    description: >
      The sensitivity map (`snakemake sensitivity`, not part of the default run): each parameter stepped
      up and down around the default point, every row measured with the calibration's machinery and
      common random numbers (docs/sensitivity.md).
    required: [bed, seed, parameters, metrics]
    properties:
      bed: {type: string, description: "the bed every condition runs on; the parameters edit it or dem3d"}
      output_dir: {type: string, pattern: "^results/[A-Za-z0-9_/]+$", default: results/sensitivity,
                   description: "where the map's points, jacobian.nc, heatmap and summary go"}
      seed: {type: integer, minimum: 0, description: "the balls' draws, the same at every point (CRN)"}
      n_boot: {type: integer, minimum: 0, default: 50, description: "bootstrap replicates of alpha per condition (theta_T's CI in the point files)"}
      n_resample: {type: integer, minimum: 0, default: 200,
                   description: "paired bootstrap replicates over balls for the CIs of the changes"}
      draws:
        type: array
        items: {type: integer, minimum: 0}
        uniqueItems: true
        description: "other draws of the bed: the default point with only beds.<bed>.seed set to each (the spread over draws)"
      parameters:
        type: object
        minProperties: 1
        propertyNames: {$ref: "#/$defs/name"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [paths, kind, step]
          properties:
            paths:
              type: array
              minItems: 1
              uniqueItems: true
              items: {type: string, pattern: "^[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)+$"}
              description: "dotted config paths stepped together"
            signs:
              type: array
              items: {enum: [-1, 1]}
              description: "per path: +1 moves with the step, -1 against it (default all +1)"
            kind:
              enum: [relative, absolute, log]
              description: "absolute x0 +- step; relative x0 (1 +- step); log x0 * step^+-1 (step a factor > 1)"
            step: {$ref: "#/$defs/positive"}
            default:
              type: [number, string]
              description: "the value at the default point where the config does not set the path (a number or a dotted path)"
            bounds:
              type: array
              minItems: 2
              maxItems: 2
              items: {type: [number, "null"]}
              description: "[low, high]: a step outside is dropped, the parameter is then one-sided"
            set:
              type: object
              propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)+$"}
              additionalProperties: {type: [number, string, boolean]}
              description: "paths set to a fixed value at both steps (e.g. a hole radius with the hole density)"
      metrics:
        type: object
        minProperties: 1
        description: "scorecard row id -> how the reduced campaign set measures it"
        additionalProperties:
          type: object
          additionalProperties: false
          required: [kind, D_mm, theta_deg, Xi_cm, n_balls]
          properties:
            kind: {enum: [K, V_l, theta_T, theta_AB, alpha, peak, travel, trapped_fraction]}
            D_mm: {$ref: "#/$defs/positive"}
            theta_deg:
              oneOf: [{type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}, {$ref: "#/$defs/angle_list"}]
            Xi_cm:
              oneOf: [{$ref: "#/$defs/positive"}, {$ref: "#/$defs/positive_list"}]
            n_balls: {type: integer, minimum: 1}
            min_trapped_fraction: {type: number, minimum: 0, maximum: 1, default: 0.9}
            expect: {enum: [trapped, moving], description: "trapped_fraction rows: which side passes"}
      not_covered:
        type: object
        additionalProperties: {type: string}
        description: "scorecard row id -> why the reduced set cannot measure it (listed in summary.md)"
