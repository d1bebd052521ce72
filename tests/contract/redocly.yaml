# Redocly CLI lint configuration for api/openapi.yaml (used by lint.test.mjs and `npm run lint`).
# Everything of the `recommended` ruleset stays on except three rules that do not fit this service, and
# one is configured:
extends:
  - recommended
rules:
  # The project has not chosen a licence yet; inventing one in the contract is not this file's call.
  info-license: off
  # GET /healthz has no client error of its own (it needs no token); listing a 4XX there would make the
  # contract inexact. Unknown paths (404), unsupported methods (405) and the like are described once, in
  # components/responses ("Answers outside the operations").
  operation-4xx-response: off
  # NotFound, MethodNotAllowed, OptionsAnswer, PreflightForbidden, BadRequest and UriTooLong in
  # components/responses are deliberately attached to no operation (the server answers them outside every
  # operation); the contract tests validate those answers against them (lib/openapi.mjs allowedResponses).
  no-unused-components: off
  # Examples are checked against their schemas as the schemas are written: by default this rule also
  # forbids, in every subschema, the properties that subschema does not list itself, which misfires on the
  # if/then/else of Problem413 and ForcesResponse. contract.test.mjs validates every example with Ajv
  # (strict, JSON Schema 2020-12) too, and sends those with an x-request.
  no-invalid-media-type-examples:
    severity: error
    allowAdditionalProperties: true
