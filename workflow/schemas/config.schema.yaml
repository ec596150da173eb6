$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  stokescradle workflow configuration (config/config.yaml; every key is documented in
  config/README.md). Strict: an unknown key anywhere is an error, so a typo stops `snakemake -n`
  naming the key instead of silently turning a feature off.
type: object
additionalProperties: false
required: [solver, paper_method, paper_check, paper_method_scan, notebooks, methods, figures, pairwise_models, chains, capillary, lammps, lammps_gas]
definitions:
  range:
    type: object
    additionalProperties: false
    required: [start, stop, num]
    properties:
      start: {type: number}
      stop: {type: number}
      num: {type: integer, minimum: 2, maximum: 100000}
      scale: {enum: [linear, log]}
  scene:
    type: object
    additionalProperties: false
    properties:
      St: {type: number, exclusiveMinimum: 0}
      h_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      e_dry: {type: number, exclusiveMinimum: 0, maximum: 1}
      hf23: {type: number, exclusiveMinimum: 0}
      d23: {type: number, minimum: 0}
      h23_0: {type: number, exclusiveMinimum: 0}
      h23_0_um: {type: number, exclusiveMinimum: 0}
      preset: {enum: [fig16-stainless, fig16-chrome, fig17-chrome, fig18-chrome, sec63-donahue]}
      label: {type: string}
  caption: {type: string, minLength: 1}
  St_list: {type: array, minItems: 2, maxItems: 40, items: {type: number, minimum: 0.01, maximum: 1000}}
  dem_numerics:
    type: object
    additionalProperties: false
    properties:
      steps_per_contact: {type: integer, minimum: 10, maximum: 1000}
      overlap: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      v_rest: {type: number, exclusiveMinimum: 0, maximum: 0.01}
  xtol: {type: number, exclusiveMinimum: 0, maximum: 0.01}
  e_dry_list: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 1}}
  h_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  study:
    type: object
    additionalProperties: false
    required: [caption]
    properties:
      caption: {$ref: "#/definitions/caption"}
  capillary_map:
    type: object
    additionalProperties: false
    required: [figure, Ca, caption]
    properties:
      figure: {enum: [fig08, fig14, fig15]}
      Ca: {type: array, minItems: 1, uniqueItems: true, items: {type: number, exclusiveMinimum: 0}}
      caption: {$ref: "#/definitions/caption"}
  # one schema per kind of figure: exactly the keys that kind reads
  gaptime:
    type: object
    additionalProperties: false
    required: [kind, caption, t_max, scenes]
    properties:
      kind: {const: gaptime}
      caption: {$ref: "#/definitions/caption"}
      t_max: {type: number, exclusiveMinimum: 0, maximum: 10000}
      scenes: {type: array, minItems: 1, items: {$ref: "#/definitions/scene"}}
  restitution:
    type: object
    additionalProperties: false
    required: [kind, caption, St, xtol, curves]
    properties:
      kind: {const: restitution}
      caption: {$ref: "#/definitions/caption"}
      St: {$ref: "#/definitions/range"}
      xtol: {$ref: "#/definitions/xtol"}
      scene: {$ref: "#/definitions/scene"}
      curves: {type: array, minItems: 1, items: {$ref: "#/definitions/scene"}}
      show_e12_s: {type: boolean}
      experiments_note: {type: boolean}
  map:
    type: object
    additionalProperties: false
    required: [kind, caption, St, xtol, y, scene]
    properties:
      kind: {const: map}
      caption: {$ref: "#/definitions/caption"}
      St: {$ref: "#/definitions/range"}
      xtol: {$ref: "#/definitions/xtol"}
      chunks: {type: integer, minimum: 1}
      y_levels: {type: integer, minimum: 0, maximum: 12}
      y:
        type: object
        additionalProperties: false
        required: [name, start, stop, num]
        properties:
          name: {enum: [h_min, d23, hf23]}
          start: {type: number, minimum: 0}
          stop: {type: number, exclusiveMinimum: 0}
          num: {type: integer, minimum: 2, maximum: 100000}
      scene: {$ref: "#/definitions/scene"}
  closed_times:
    type: object
    additionalProperties: false
    required: [kind, caption, St_over_St_s, h_min]
    properties:
      kind: {const: closed_times}
      caption: {$ref: "#/definitions/caption"}
      St_over_St_s: {$ref: "#/definitions/range"}
      h_min: {type: array, minItems: 1, items: {$ref: "#/definitions/h_min"}}
  closed_restitution:
    type: object
    additionalProperties: false
    required: [kind, caption, St_over_St_s, h_min, e_dry]
    properties:
      kind: {const: closed_restitution}
      caption: {$ref: "#/definitions/caption"}
      St_over_St_s: {$ref: "#/definitions/range"}
      h_min: {$ref: "#/definitions/h_min"}
      e_dry: {$ref: "#/definitions/e_dry_list"}
  closed_regimes:
    type: object
    additionalProperties: false
    required: [kind, caption, St_over_St_s, h_min, e_dry]
    properties:
      kind: {const: closed_regimes}
      caption: {$ref: "#/definitions/caption"}
      St_over_St_s: {$ref: "#/definitions/range"}
      h_min: {$ref: "#/definitions/h_min"}
      e_dry: {$ref: "#/definitions/e_dry_list"}
      d23_max: {type: number, exclusiveMinimum: 0}
  glass:
    type: object
    additionalProperties: false
    required: [kind, caption, St, presets]
    properties:
      kind: {const: glass}
      caption: {$ref: "#/definitions/caption"}
      St: {$ref: "#/definitions/range"}
      presets: {type: array, minItems: 1, items: {enum: [fig16-stainless, fig16-chrome, fig17-chrome, fig18-chrome]}}
properties:
  solver:
    type: object
    additionalProperties: false
    required: [rtol, atol, v_rest]
    properties:
      rtol: {type: number, minimum: 2.2e-14, maximum: 1.0e-3}
      atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
      v_rest: {type: number, exclusiveMinimum: 0, maximum: 1.0e-2}
  paper_check:
    type: object
    additionalProperties: false
    required: [chunks]
    properties:
      chunks: {type: integer, minimum: 1}
  paper_method:
    type: object
    additionalProperties: false
    required: [dt, T]
    properties:
      dt: {type: number, exclusiveMinimum: 0, maximum: 0.1}
      T: {type: number, exclusiveMinimum: 0}
  methods:
    type: object
    additionalProperties: false
    required: [repeats, work_precision, stability]
    properties:
      repeats: {type: integer, minimum: 1}
      work_precision: {$ref: "#/definitions/study"}
      stability: {$ref: "#/definitions/study"}
  notebooks:
    type: object
    additionalProperties: false
    required: [cell_timeout, timeout, parts]
    properties:
      cell_timeout: {type: integer, minimum: 1}
      timeout: {type: integer, minimum: 1}
      parts:
        type: object
        propertyNames: {pattern: "^[0-9]{2}_[a-z_]+$"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [title, figures]
          properties:
            title: {type: string}
            figures: {type: integer, minimum: 0}
  paper_method_scan:
    type: object
    additionalProperties: false
    required: [dt, T]
    properties:
      dt: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 0.1}, minItems: 1}
      T: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
  pairwise_models:
    type: object
    additionalProperties: false
    required: [maps, n_St, n_y, stiffness, caption]
    properties:
      maps: {type: array, minItems: 1, items: {enum: [fig08, fig14, fig15]}}
      n_St: {type: integer, minimum: 2, maximum: 200}
      n_y: {type: integer, minimum: 2, maximum: 200}
      stiffness: {type: array, minItems: 2, items: {type: number, minimum: 10}}
      caption: {$ref: "#/definitions/caption"}
  chains:
    type: object
    additionalProperties: false
    required: [cradle, striker, wall]
    properties:
      cradle:
        type: object
        additionalProperties: false
        required: [N, St, h_min, e_dry, xtol, caption]
        properties:
          N: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 2, maximum: 20}}
          St: {$ref: "#/definitions/range"}
          h_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          e_dry: {type: number, exclusiveMinimum: 0, maximum: 1}
          xtol: {type: number, minimum: 1.0e-12, maximum: 0.1}
          caption: {$ref: "#/definitions/caption"}
      striker:
        type: object
        additionalProperties: false
        required: [St, ratio, h_min, e_dry, xtol, caption]
        properties:
          St: {$ref: "#/definitions/range"}
          ratio: {$ref: "#/definitions/range"}
          h_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          e_dry: {type: number, exclusiveMinimum: 0, maximum: 1}
          xtol: {type: number, minimum: 1.0e-12, maximum: 0.1}
          y_levels: {type: integer, minimum: 0, maximum: 10}
          caption: {$ref: "#/definitions/caption"}
      wall:
        type: object
        additionalProperties: false
        required: [St, e_dry, h_min, caption]
        properties:
          St: {$ref: "#/definitions/range"}
          e_dry: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 1}}
          h_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          caption: {$ref: "#/definitions/caption"}
  capillary:
    type: object
    additionalProperties: false
    required: [St_s, map, fig14]
    properties:
      St_s:
        type: object
        additionalProperties: false
        required: [Ca, quote, h_min, e_dry, xtol, caption]
        properties:
          Ca: {$ref: "#/definitions/range"}
          quote: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
          h_min: {$ref: "#/definitions/h_min"}
          e_dry: {$ref: "#/definitions/e_dry_list"}
          xtol: {type: number, minimum: 1.0e-12, maximum: 0.1}
          caption: {$ref: "#/definitions/caption"}
      map: {$ref: "#/definitions/capillary_map"}
      fig14:
        allOf:
          - {$ref: "#/definitions/capillary_map"}
          - {properties: {Ca: {maxItems: 1}}}
  figures:
    type: object
    propertyNames: {pattern: "^fig(0[3-9]|1[0-8])$"}
    required: [fig03, fig04, fig05, fig06, fig07, fig08, fig09, fig10, fig11, fig12, fig13, fig14,
               fig15, fig16, fig17, fig18]
    additionalProperties:
      type: object
      required: [kind]
      properties:
        kind: {enum: [gaptime, restitution, map, closed_times, closed_restitution, closed_regimes, glass]}
      allOf:
        - if: {properties: {kind: {const: gaptime}}}
          then: {$ref: "#/definitions/gaptime"}
        - if: {properties: {kind: {const: restitution}}}
          then: {$ref: "#/definitions/restitution"}
        - if: {properties: {kind: {const: map}}}
          then: {$ref: "#/definitions/map"}
        - if: {properties: {kind: {const: closed_times}}}
          then: {$ref: "#/definitions/closed_times"}
        - if: {properties: {kind: {const: closed_restitution}}}
          then: {$ref: "#/definitions/closed_restitution"}
        - if: {properties: {kind: {const: closed_regimes}}}
          then: {$ref: "#/definitions/closed_regimes"}
        - if: {properties: {kind: {const: glass}}}
          then: {$ref: "#/definitions/glass"}
  lammps:
    type: object
    additionalProperties: false
    required: [numerics, pair, maps, line, convergence, mpi, caption]
    properties:
      numerics: {$ref: "#/definitions/dem_numerics"}
      pair:
        type: object
        additionalProperties: false
        required: [St, h_min, e_dry]
        properties:
          St: {$ref: "#/definitions/St_list"}
          h_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          e_dry: {type: number, exclusiveMinimum: 0, maximum: 1}
          numerics: {$ref: "#/definitions/dem_numerics"}
      maps:
        type: object
        minProperties: 1
        additionalProperties: false
        patternProperties:
          "^fig(08|14|15)$":
            type: object
            additionalProperties: false
            required: [St, y]
            properties:
              St: {$ref: "#/definitions/St_list"}
              y: {type: array, minItems: 1, maxItems: 20, items: {type: number, minimum: 0, maximum: 100}}
      line:
        type: object
        additionalProperties: false
        required: [figure, scene, St]
        properties:
          figure: {enum: [fig07]}
          scene: {$ref: "#/definitions/scene"}
          St: {$ref: "#/definitions/St_list"}
      convergence:
        type: object
        additionalProperties: false
        required: [St, h_min, e_dry, steps_per_contact]
        properties:
          St: {type: number, minimum: 0.01, maximum: 1000}
          h_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          e_dry: {type: number, exclusiveMinimum: 0, maximum: 1}
          steps_per_contact: {type: array, minItems: 2, maxItems: 10, items: {type: integer, minimum: 10, maximum: 1000}}
      mpi: {$ref: "#/definitions/scene"}
      caption: {$ref: "#/definitions/caption"}
  lammps_gas:
    type: object
    additionalProperties: false
    required: [gas, laws, ranks, caption]
    properties:
      gas:
        type: object
        additionalProperties: false
        properties:
          St: {type: number, minimum: 0.01, maximum: 10000}
          h_min: {type: number, minimum: 0.001, maximum: 0.5}
          e_dry: {type: number, minimum: 0.001, maximum: 1}
          n_side: {type: integer, minimum: 2, maximum: 20}
          phi: {type: number, minimum: 0.01, maximum: 0.3}
          t_end: {type: number, minimum: 0.001, maximum: 1000}
          n_out: {type: integer, minimum: 1, maximum: 100}
          seed: {type: integer, minimum: 1, maximum: 2147483648}
          steps_per_contact: {type: integer, minimum: 10, maximum: 1000}
          overlap: {type: number, minimum: 0.001, maximum: 0.5}
      laws: {type: array, minItems: 1, uniqueItems: true, items: {enum: [paper, stock]}}
      ranks: {type: array, minItems: 1, uniqueItems: true, contains: {const: 1}, items: {type: integer, minimum: 1, maximum: 4}}
      caption: {$ref: "#/definitions/caption"}
