$schema: "https://json-schema.org/draft/2020-12/schema"
description: stokescradle workflow configuration
type: object
required: [solver, paper_method, paper_check, paper_method_scan, notebooks, methods, figures]
definitions:
  range:
    type: object
    required: [start, stop, num]
    properties:
      start: {type: number}
      stop: {type: number}
      num: {type: integer, minimum: 2}
    additionalProperties: false
  scene:
    type: object
    properties:
      St: {type: number, exclusiveMinimum: 0}
      h_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      e_dry: {type: number, exclusiveMinimum: 0, maximum: 1}
      hf23: {type: number, exclusiveMinimum: 0}
      d23: {type: number, minimum: 0}
      h23_0: {type: number, exclusiveMinimum: 0}
      h23_0_um: {type: number, exclusiveMinimum: 0}
      preset: {type: string}
      label: {type: string}
properties:
  solver:
    type: object
    required: [rtol, atol, v_rest]
    properties:
      rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
      atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
      v_rest: {type: number, exclusiveMinimum: 0, maximum: 1.0e-2}
  paper_check:
    type: object
    required: [chunks]
    additionalProperties: false
    properties:
      chunks: {type: integer, minimum: 1}
  paper_method:
    type: object
    required: [dt, T]
    properties:
      dt: {type: number, exclusiveMinimum: 0, maximum: 0.1}
      T: {type: number, exclusiveMinimum: 0}
  methods:
    type: object
    required: [repeats, work_precision, stability]
    properties:
      repeats: {type: integer, minimum: 1}
  notebooks:
    type: object
    required: [cell_timeout, timeout, parts]
    properties:
      cell_timeout: {type: integer, minimum: 1}
      timeout: {type: integer, minimum: 1}
      parts:
        type: object
        additionalProperties:
          type: object
          required: [title, figures]
          additionalProperties: false
          properties:
            title: {type: string}
            figures: {type: integer, minimum: 0}
  paper_method_scan:
    type: object
    required: [dt, T]
    properties:
      dt: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 0.1}, minItems: 1}
      T: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
  figures:
    type: object
    propertyNames: {pattern: "^fig(0[3-9]|1[0-8])$"}
    minProperties: 16
    additionalProperties:
      type: object
      required: [kind, caption]
      properties:
        kind: {enum: [gaptime, restitution, map, closed_times, closed_restitution, closed_regimes, glass]}
        caption: {type: string}
        t_max: {type: number, exclusiveMinimum: 0}
        xtol: {type: number, exclusiveMinimum: 0, maximum: 0.01}
        chunks: {type: integer, minimum: 1}
        y_levels: {type: integer, minimum: 0, maximum: 12}
        St: {$ref: "#/definitions/range"}
        St_over_St_s: {$ref: "#/definitions/range"}
        y:
          type: object
          required: [name, start, stop, num]
          properties:
            name: {enum: [h_min, d23, hf23]}
        scene: {$ref: "#/definitions/scene"}
        scenes: {type: array, items: {$ref: "#/definitions/scene"}, minItems: 1}
        curves: {type: array, items: {$ref: "#/definitions/scene"}, minItems: 1}
        h_min:
          oneOf:
            - {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
            - {type: array, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}}
        e_dry: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1}}
        presets: {type: array, items: {type: string}}
