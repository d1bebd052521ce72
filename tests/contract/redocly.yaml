# Redocly CLI lint configuration for api/openapi.yaml (used by lint.test.mjs and `npm run lint`).
# Everything of the `recommended` ruleset stays on except three rules that do not fit this service:
extends:
  - recommended
rules:
  # The project has not chosen a licence yet; inventing one in the contract is not this file's call.
  info-license: off
  # GET /healthz, /model and /openapi.yaml have no client error of their own; listing a 4XX there would
  # make the contract inexact. Unknown paths and unsupported methods (404) are described once, in
  # components/responses/NotFound.
  operation-4xx-response: off
  # components/responses/NotFound is deliberately attached to no operation (the server answers it outside
  # every operation: unknown path or method); the contract tests validate those answers against it.
  no-unused-components: off
