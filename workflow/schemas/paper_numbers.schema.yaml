$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  config/paper_numbers.yaml: every number the paper quotes, how the model computes it, and the
  verdict last recorded. Strict: an unknown key is an error (documented in config/README.md).
type: object
required: [entries]
additionalProperties: false
definitions:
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
      Pg: {type: number, exclusiveMinimum: 0}
      doublet: {type: boolean}
      preset: {enum: [fig16-stainless, fig16-chrome, fig17-chrome, fig18-chrome, sec63-donahue]}
  event:
    type: object
    additionalProperties: false
    required: [kind, scene, pair, event]
    properties:
      kind: {const: event}
      scene: {$ref: "#/definitions/scene"}
      pair: {enum: ["12", "23"]}
      event: {enum: [touch, contact, separate]}
  outcome:
    type: object
    additionalProperties: false
    required: [kind, scene]
    properties:
      kind: {const: outcome}
      scene: {$ref: "#/definitions/scene"}
  transition:
    type: object
    additionalProperties: false
    required: [kind, scene, lo, hi]
    properties:
      kind: {const: transition}
      scene: {$ref: "#/definitions/scene"}
      variable: {enum: [St, d23, h_min, hf23, e_dry]}
      lo: {type: number}
      hi: {type: number}
      by: {enum: [outcome, ultimate, temporary, prefix]}
      xtol: {type: number, exclusiveMinimum: 0}
  closed:
    type: object
    additionalProperties: false
    required: [kind, expr]
    properties:
      kind: {const: closed}
      expr: {enum: [St_s, window_lo, window_hi, branch_512_ratio, branch_521_ratio, branch_split,
                    glass_St_s, h_e, h_g]}
      args:
        type: object
        additionalProperties: false
        properties:
          h_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          e_dry: {type: number, exclusiveMinimum: 0, maximum: 1}
          d23: {type: number, minimum: 0}
          v_r: {type: number, exclusiveMinimum: 0}
          preset: {enum: [fig16-stainless, fig16-chrome, fig17-chrome, fig18-chrome, sec63-donahue]}
properties:
  entries:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [id, source, quoted, how, expect]
      properties:
        id: {type: string, pattern: "^[a-z0-9]+\\.[A-Za-z0-9_.]+$"}
        source: {type: string}
        quoted: {type: [number, string]}
        tolerance: {type: number, minimum: 0}
        expect: {enum: [reproduced, paper_method_only, not_reproduced]}
        note: {type: string}
        how:
          type: object
          required: [kind]
          properties:
            kind: {enum: [event, outcome, transition, closed]}
          allOf:
            - if: {properties: {kind: {const: event}}}
              then: {$ref: "#/definitions/event"}
            - if: {properties: {kind: {const: outcome}}}
              then: {$ref: "#/definitions/outcome"}
            - if: {properties: {kind: {const: transition}}}
              then: {$ref: "#/definitions/transition"}
            - if: {properties: {kind: {const: closed}}}
              then: {$ref: "#/definitions/closed"}
