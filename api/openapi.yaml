openapi: 3.1.0
info:
  title: lemmm HTTP API
  version: 0.1.0
  summary: What the 43 leg muscles of the LEMMM model do during a movement.
  description: |
    `lemmm-server` computes, frame by frame, the three stages of the LEMMM lower-extremity muscle model
    (M. Sellberg's thesis, after Delp 1990; see the project's DESIGN.md):

    1. `POST /geometry`: musculotendon lengths, shortening velocities, generalized moment arms and the
       thesis' moment vectors;
    2. `POST /muscle-state`: everything of /geometry plus the musculotendon actuator at full activation
       (fiber and tendon lengths, pennation, fiber velocity, static, tendon and dynamic force, fiber state);
    3. `POST /forces`: the static optimization of Section 4.3 (individual muscle forces that produce the
       given joint torques), plus any quantity of the first two stages on request.

    All three take the same body, a **trial** (`Trial`): a `time` series and per-coordinate series with one
    value per time entry. The service is stateless: frames are independent once speeds are known.
    `GET /livez`, `GET /readyz` and `GET /healthz` serve the probes, `GET /model`, `GET /metrics` and
    `GET /openapi.yaml` the model, the server's Prometheus metrics and this document. `GET /` serves the clinic web app (`/app.js`,
    `/app.css`), a client of this API.

    ## Versions and provenance
    * **Paths.** The operations are served under `/v1/` (server `/v1`: `POST /v1/forces`, `GET /v1/model`)
      and, as aliases that answer exactly the same, at their unversioned paths (server `/`). The probes,
      `/metrics` and the web app have only their unversioned paths (their path items' `servers`).
    * **`meta`.** Every compute answer says where it comes from (schema `Meta`): the API and server
      versions, the git commit of the build, the model's name and the SHA-256 of its file, the subject's
      SHA-256, the sides and, for `/forces`, the options after defaults. Table answers send it as the
      `X-Lemmm-Meta` header (and a Storage file as `lemmm_*` header lines).
    * **`X-Lemmm-Version`** (the server's version) is on every answer; `GET /metrics` has
      `lemmm_build_info`.

    ## Conventions
    * **Units.** Responses are SI throughout: time s, lengths m, velocities m/s, forces N, torques N m,
      angles rad, angular velocities rad/s; dimensionless quantities have unit `1`. Every 200 response
      repeats the unit of each quantity it carries in `units`. In a request only angles may be given in
      degrees (`units.angle`), which applies to `coordinates` and `speeds`.
    * **Series.** Every quantity is a series over frames: a JSON array with one finite number per `time`
      entry, frame 0 first. Per-muscle quantities with several components are objects of series.
    * **Coordinates** (Table 4.3, OpenSim gait2392 signs for the right leg), in this order:
      `hip_flexion` (θ1, + flexion), `hip_adduction` (θ2, + adduction), `hip_rotation` (θ3, + internal
      rotation), `knee_angle` (θ4, + extension, flexion is negative), `ankle_angle` (θ6, + dorsiflexion),
      `subtalar_angle` (θ7, + inversion), `mtp_angle` (θ8, + extension). The patella angle θ5
      (`patella_angle`) is computed from `knee_angle` and only appears in responses. Torques exist for the
      first six (the MTP carries no torque). The ranges of the coordinates are served by `GET /model`.
    * **Muscles** are keyed by id (OpenSim gait2392 names without side suffix) in the thesis' order 1-43:
      1 `glut_med1`, 2 `glut_med2`, 3 `glut_med3`, 4 `glut_min1`, 5 `glut_min2`, 6 `glut_min3`,
      7 `glut_max1`, 8 `glut_max2`, 9 `glut_max3`, 10 `add_mag1`, 11 `add_mag2`, 12 `add_mag3`,
      13 `add_long`, 14 `add_brev`, 15 `pect`, 16 `iliacus`, 17 `psoas`, 18 `quad_fem`, 19 `gem`,
      20 `peri`, 21 `rect_fem`, 22 `semimem`, 23 `semiten`, 24 `bifemlh`, 25 `grac`, 26 `sar`, 27 `tfl`,
      28 `vas_med`, 29 `vas_int`, 30 `vas_lat`, 31 `bifemsh`, 32 `med_gas`, 33 `lat_gas`, 34 `soleus`,
      35 `tib_post`, 36 `tib_ant`, 37 `flex_dig`, 38 `flex_hal`, 39 `per_brev`, 40 `per_long`,
      41 `per_tert`, 42 `ext_dig`, 43 `ext_hal`. Every 200 response of the compute endpoints has all 43,
      in this order.
    * **JSON.** Request bodies are UTF-8 JSON (RFC 8259); a UTF-8 byte order mark before the value is
      ignored. A key repeated in any object is a 422 (pointer of the repeated key), since which value was
      meant is ambiguous.

    ## HTTP
    * **Request ids.** Every response carries `X-Request-Id`: the request's own `X-Request-Id` when it
      matches `^[A-Za-z0-9._:-]{1,128}$`, otherwise a new random UUID (version 4). The server's log line of
      the request carries the same id.
    * **Authentication** (security scheme `bearerAuth`). Only when the server was started with a token
      (`LEMMM_AUTH_TOKEN`, or a file given by `--auth-token-file`/`LEMMM_AUTH_TOKEN_FILE`): then every
      operation of this document except the probes (`GET /livez`, `/readyz`, `/healthz`) and the web app's files (`GET /`, `/app.js`,
      `/app.css`: a browser cannot send a token to load a page; the app sends it with its API requests)
      needs `Authorization: Bearer <token>`; without it
      the answer is 401 with `WWW-Authenticate: Bearer realm="lemmm"`, with a wrong token the same 401
      with `WWW-Authenticate: Bearer realm="lemmm", error="invalid_token"`. A server without a token needs
      none (hence the empty alternative in `security`). CORS preflights never need the token, nor do the
      answers outside the operations (404, 405 on methods other than GET and HEAD, OPTIONS); `GET` or
      `HEAD` on a compute path is answered 401 before its 405.
    * **CORS.** With `--cors-origins a,b` (`LEMMM_CORS_ORIGINS`; `*` for any origin), a request whose
      `Origin` is allowed gets `Access-Control-Allow-Origin` (the origin, with `Vary: Origin, Accept-Encoding`; or `*`) and
      `Access-Control-Expose-Headers: X-Request-Id, Retry-After` on its response, whatever the status. A
      preflight (`OPTIONS` with `Origin` and `Access-Control-Request-Method`, on any path) is answered 204
      with `Access-Control-Allow-Methods: GET, POST, OPTIONS`, `Access-Control-Allow-Headers:
      Authorization, Content-Type, X-Request-Id` and `Access-Control-Max-Age: 600`, or 403 from an origin
      that is not allowed. Other origins get no CORS header. Without `--cors-origins` no origin is allowed.
    * **Compression.** With `Accept-Encoding: gzip` (or `br`) the `application/json` and `text/plain`
      responses (the compute results, `/model`, `/healthz`, `/metrics`) are compressed
      (`Content-Encoding`); problem documents and `/openapi.yaml` are not. Request bodies may be sent with
      `Content-Encoding` `identity`, `gzip`, `deflate` or `br` (anything else is a 415); the body limit
      applies to the decompressed bytes.
        * **Admin listener.** With `--admin-port` (`LEMMM_ADMIN_PORT`) the server also listens there, with
      connection threads of its own, for `GET /livez`, `/readyz`, `/healthz` and `/metrics` only (any
      other path there is a 404), so that probes answer even while every connection thread of the main
      port is busy.
    * **Streaming.** A compute response estimated above 1 MiB (a long trial, or many outputs) is sent with
      `Transfer-Encoding: chunked` as it is formatted, without `Content-Length`; its status and headers are
      final (every frame was computed before the first byte is sent).
    * **Connections.** HTTP/1.1 with keep-alive (at most `--keep-alive-requests`, default 100, requests per
      connection; idle connections close after `--keep-alive-timeout-s`, default 5 s). After an answer to a
      request whose body was not read completely (408, 413 with a `Content-Length` over the limit, ...)
      the server closes the connection with a lingering close: it shuts down its side for writing and reads
      and discards what the client still sends (at most 10 s, 5 s without data, 256 MiB) before closing,
      so that a client that writes its whole body before reading still receives the answer. `HEAD` is
      answered on the GET paths (same headers, no body).

    ## Limits
    Each limit has a flag and an environment variable (`lemmm-server --help`); the flag wins.

    | limit | default | flag (environment) | answer |
    |---|---|---|---|
    | request body (after decompression) | 64 MiB = 67108864 bytes | `--max-body-bytes` (`LEMMM_MAX_BODY_BYTES`) | 413 `Payload too large` |
    | frames (`time` entries) per request | 100000 | `--max-frames` (`LEMMM_MAX_FRAMES`) | 413 `Too many frames`, pointer `/time` |
    | JSON values in the body (what a trial of `--max-frames` frames can hold: 21 per frame, plus 4096) | 2104096 | `--max-frames` | 413 `Too many values`, pointer `""` |
    | request bodies held at once by all connections | 1 GiB = 1073741824 bytes | `--max-inflight-body-bytes` (`LEMMM_MAX_INFLIGHT_BODY_BYTES`) | 503 `Server busy` (`Retry-After: 1`), connection closed |
    | time for one request: reading its body, queueing and computing | 120 s | `--request-timeout-s` (`LEMMM_REQUEST_TIMEOUT_S`) | 408 while the body arrives, 503 `Request time limit exceeded` (`Retry-After: 5`) once computing |
    | idle time between two reads of a request | 5 s | `--read-timeout-s` (`LEMMM_READ_TIMEOUT_S`) | 408 |
    | frame chunks waiting for a worker (a request takes min(frames, 4 × threads, queue capacity) chunks, all or none: an idle server always accepts one) | 4096 | `--queue-capacity` (`LEMMM_QUEUE_CAPACITY`) | 503 `Server busy` (`Retry-After: 1`) |
    | nesting of arrays and objects (the top-level value is level 1) | 32 levels | (fixed) | 400 `JSON nested too deeply` |
    | request line (method, target and version) | 8192 bytes | (fixed) | 414 |
    | a header line | 8192 bytes | (fixed) | 400 `Bad request` |
    | connections served at once (more wait to be accepted) | 128 | `--connection-threads` (`LEMMM_CONNECTION_THREADS`) | |
    | accepting and serving after SIGTERM, `/readyz` 503 | 5 s | `--shutdown-delay-s` (`LEMMM_SHUTDOWN_DELAY_S`) | |
    | requests in flight after the shutdown delay | 30 s | `--drain-timeout-s` (`LEMMM_DRAIN_TIMEOUT_S`) | exit status 1 |
    | frame chunks waiting above which `/readyz` is 503 `busy` | half of `--queue-capacity` | `--ready-queue-threshold` (`LEMMM_READY_QUEUE_THRESHOLD`) | |
    | solvers a request may choose | `dual_newton,ipopt` | `--solvers` (`LEMMM_SOLVERS`) | 422 `solver_not_allowed` |

    The body limit is checked against `Content-Length` before the body is read, and while a chunked (or
    compressed) body is read. The request time limit is checked as the body's bytes arrive and between the
    frames being computed, so a 408 comes at most one read timeout after the limit and a 503 at most one
    frame's computation after it.

    ## Shutdown
    On SIGTERM (or SIGINT) the server first waits `--shutdown-delay-s` (default 5 s) while it still accepts
    and serves every request, `GET /readyz` and `GET /healthz` answering 503 (`draining`), so that load
    balancers stop sending it requests; kept-alive connections are closed after their current request.
    Then it drains: it closes its listening socket (new connections are refused), lets every request in
    flight complete and be written, and exits with status 0. It exits with status 1 if the drain takes
    longer than `--drain-timeout-s`, or on a signal during the drain; a second signal during the delay
    starts the drain at once. `GET /livez` answers 200 until the process exits.

    ## Errors
    Every error is an RFC 9457 problem document (`application/problem+json`, schema `Problem`): a `type`
    URI for each kind of problem (schema `ProblemType`, whose table lists them with their status, title
    and cause; generated from the server's own table), `instance` the request's id, and `errors` listing
    the offending parts of the request body as JSON pointers (RFC 6901), each with a machine-readable
    `code` (schema `ProblemItemCode`) and a message.
    A request body is validated as a whole before anything is computed, so a 422 lists every problem of
    the trial (at most 50; `detail` gives the total). Nothing is partially computed and silently returned.
    The checks come in this order: the request line and headers (400, 414; also 400 for two
    `Content-Length` headers, `Content-Length` with `Transfer-Encoding`, a `Transfer-Encoding` other than
    `chunked`, or a NUL byte in a header, each closing the connection; 415 for an unsupported
    `Content-Encoding` or a multipart body on a compute path); 411 for a POST, PUT or PATCH with neither
    `Content-Length` nor `Transfer-Encoding` (on any path, before routing); the route (404, 405); the
    token (401); the body's size, the bodies held at once, and its arrival (413, 503, 408); its
    Content-Type (415); its JSON (400, nesting 400, 413 values, 413 frames, 422 duplicate keys and numbers
    beyond double range); the trial (422); the queue and the computation (503).

    * 400: the body is not JSON (`Malformed JSON`, pointer of the place where parsing broke; bytes after a
      NUL are never ignored), nests more than 32 levels deep (`JSON nested too deeply`), its chunked
      framing or content encoding is broken, or the HTTP request itself is not valid HTTP/1.1 (`Bad
      request`: an unknown method token, a malformed request line or header, ambiguous framing);
    * 401: a token is required and missing or wrong (see Authentication);
    * 403: a CORS preflight from an origin that is not allowed;
    * 404: an unknown path (`NotFound`, answered outside the operations);
    * 405: a method a listed path does not support (for instance `GET /forces`, `DELETE /forces`,
      `POST /healthz`, `PUT /model`): `MethodNotAllowed`, with `Allow`;
    * 408: the request body did not arrive within the request time limit, or stalled longer than the read
      timeout; the connection is closed;
    * 411: a POST, PUT or PATCH with neither `Content-Length` nor `Transfer-Encoding`: refused at once;
    * 413: the body is larger than `--max-body-bytes` (`Payload too large`), holds more JSON values than
      a trial of `--max-frames` frames can (`Too many values`, pointer `""`), or the trial has more frames
      than `--max-frames` (`Too many frames`, pointer `/time`);
    * 414: the request line is longer than 8192 bytes;
    * 415: the Content-Type is not `application/json` (parameters such as `charset` are allowed);
    * 422: well-formed JSON that is not a valid trial, including a repeated key, a number beyond the range
      of double precision (such as `1e400`) and the input limits (see `Trial`);
    * 503: the worker queue is full, or the request bodies being received would exceed
      `--max-inflight-body-bytes` (`Server busy`, `Retry-After: 1`), or computing did not finish within the
      request time limit (`Request time limit exceeded`, `Retry-After: 5`; nothing is returned: split the
      trial); `GET /healthz` and `GET /readyz` from SIGTERM on, and `GET /readyz` while the queue is above
      its threshold (these two are probes' answers, not refusals);
    * 500: an unexpected internal error.

    ## Answers outside the operations
    Some answers belong to no operation of this document, and are described once in
    `components/responses`: `NotFound` (404, unknown paths, any method), `MethodNotAllowed` (405, a listed
    path with a method it does not list; 401 first for `GET`/`HEAD` on a compute path when a token is
    required), `LengthRequired` (411, a POST to any path), `OptionsAnswer` (204, `OPTIONS` on a listed path,
    or a CORS preflight on any path), `PreflightForbidden` (403), `BadRequest` (400, a request that is not
    valid HTTP/1.1) and `UriTooLong` (414); the last two may answer any request.
servers:
  - url: /v1
    description: |
      The versioned API, wherever `lemmm-server` runs (by default on port 8080 of every address;
      `--port`/`LEMMM_PORT` and `--host`/`LEMMM_HOST` change that): `/v1/forces`, `/v1/model`, ...
  - url: /
    description: |
      The same operations at their unversioned paths (`/forces`, `/model`, ...), aliases of the `/v1/`
      ones that answer exactly the same. The operations' own routes (`/livez`, `/readyz`, `/healthz`,
      `/metrics`) and the web app's files have only these paths (their path items say so in `servers`).
security:
  - bearerAuth: []
  - {}
tags:
  - name: compute
    description: The three stages of the model, computed over the frames of a trial.
  - name: service
    description: Liveness, the model description, metrics and this contract.
  - name: web
    description: The clinic web app, served by the server itself (its sources are the repository's `web/`).

paths:
  /geometry:
    post:
      tags: [compute]
      operationId: postGeometry
      summary: Musculotendon geometry of every muscle over a trial
      description: |
        Stage 1 (DESIGN section 3): per muscle and frame `mt_length`, `mt_shortening_velocity`,
        `moment_arms` and `moment_vectors`. `outputs` may select among these four (default: all four); any
        other quantity name is a 422 at `/outputs/<i>`. `torques` and `options` are validated but not used
        (non-empty `options` add an `options_ignored` warning). `frames` is an empty object.
      parameters:
        - $ref: '#/components/parameters/TableFormat'
        - $ref: '#/components/parameters/TableQuantity'
        - $ref: '#/components/parameters/TableCoordinate'
        - $ref: '#/components/parameters/TableComponent'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/GeometryTrial'
            examples:
              joint_angles_in_degrees:
                $ref: '#/components/examples/GeometryTrialDegrees'
          multipart/form-data:
            schema:
              $ref: '#/components/schemas/MultipartTrial'
      responses:
        '200':
          description: The geometry of the 43 muscles, one value per frame (streamed above 1 MiB).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            X-Lemmm-Meta:
              $ref: '#/components/headers/X-Lemmm-Meta'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/GeometryResponse'
              examples:
                one_frame:
                  $ref: '#/components/examples/GeometryResponseOneFrame'
            text/csv:
              schema:
                $ref: '#/components/schemas/TableText'
            text/x-opensim-storage:
              schema:
                $ref: '#/components/schemas/TableText'
        '400':
          $ref: '#/components/responses/MalformedJson'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidTrial'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /muscle-state:
    post:
      tags: [compute]
      operationId: postMuscleState
      summary: Musculotendon actuator state of every muscle at full activation
      description: |
        Stages 1 and 2 (DESIGN sections 3 and 4). `outputs` may select among the four geometry quantities
        and `fiber_length`, `tendon_length`, `tendon_strain`, `pennation_angle`,
        `fiber_shortening_velocity`, `static_force`, `tendon_force`, `dynamic_force`, `state` (default: all
        thirteen); `force` or `activation` is a 422 at `/outputs/<i>`. The muscle-state warnings
        (`tendon_strain_high`, `fiber_velocity_above_max`, `equilibrium_not_converged`, `overstretched`)
        are reported whatever `outputs` selects. `frames` is an empty object.
      parameters:
        - $ref: '#/components/parameters/TableFormat'
        - $ref: '#/components/parameters/TableQuantity'
        - $ref: '#/components/parameters/TableCoordinate'
        - $ref: '#/components/parameters/TableComponent'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/MuscleStateTrial'
            examples:
              film_angles_with_speeds:
                $ref: '#/components/examples/MuscleStateTrialFilm'
          multipart/form-data:
            schema:
              $ref: '#/components/schemas/MultipartTrial'
      responses:
        '200':
          description: The state of the 43 muscles, one value per frame (streamed above 1 MiB).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            X-Lemmm-Meta:
              $ref: '#/components/headers/X-Lemmm-Meta'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/MuscleStateResponse'
              examples:
                one_frame:
                  $ref: '#/components/examples/MuscleStateResponseOneFrame'
            text/csv:
              schema:
                $ref: '#/components/schemas/TableText'
            text/x-opensim-storage:
              schema:
                $ref: '#/components/schemas/TableText'
        '400':
          $ref: '#/components/responses/MalformedJson'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidTrial'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /forces:
    post:
      tags: [compute]
      operationId: postForces
      summary: Individual muscle forces by static optimization
      description: |
        Stages 1 to 3 (DESIGN section 5). At each frame minimises the criterion (default
        Σ (F_i/F^dyn_i)^2, Eq. 4.39) subject to 0 ≤ F_i ≤ F^dyn_i and Σ_i r_q,i F_i = T_q for every
        coordinate q whose torque the trial gives. `torques` is required, with at least one coordinate.
        `outputs` may select any of the fifteen quantities; **the default is `dynamic_force`, `force`
        and `activation`** (not all fifteen). Per-frame solver results are in `frames`; an infeasible frame
        is reported as such (status `infeasible`, warning `infeasible_frames`), never silently. With
        `options.solver` `ipopt` the frames of all requests are solved one at a time (the solver is not
        thread-safe), which makes long trials slow (tens of ms per frame): mind the request time limit.
      parameters:
        - $ref: '#/components/parameters/TableFormat'
        - $ref: '#/components/parameters/TableQuantity'
        - $ref: '#/components/parameters/TableCoordinate'
        - $ref: '#/components/parameters/TableComponent'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ForcesTrial'
            examples:
              gait_three_frames:
                $ref: '#/components/examples/ForcesTrialFilm'
              with_options:
                $ref: '#/components/examples/ForcesTrialOptions'
          multipart/form-data:
            schema:
              $ref: '#/components/schemas/MultipartTrial'
      responses:
        '200':
          description: Muscle forces and per-frame solver results (streamed above 1 MiB).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            X-Lemmm-Meta:
              $ref: '#/components/headers/X-Lemmm-Meta'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ForcesResponse'
              examples:
                one_frame:
                  $ref: '#/components/examples/ForcesResponseOneFrame'
            text/csv:
              schema:
                $ref: '#/components/schemas/TableText'
            text/x-opensim-storage:
              schema:
                $ref: '#/components/schemas/TableText'
        '400':
          $ref: '#/components/responses/MalformedJson'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidTrial'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /livez:
    servers:
      - url: /
    get:
      tags: [service]
      operationId: getLive
      summary: Liveness probe
      description: |
        200 while the process runs, from the moment it listens until it exits (through the shutdown delay
        and the drain after SIGTERM). It asks nothing of the workers or of any lock, so a busy server still
        answers at once; with `--admin-port` it is also served on the admin listener, whose threads are its
        own, so that it answers even while every connection thread of the main port is busy. Never needs a
        token. `lemmm-server --probe` GETs it (the Docker image's `HEALTHCHECK`).
      security: []
      responses:
        '200':
          description: The process runs.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Live'
              example:
                status: alive
  /readyz:
    servers:
      - url: /
    get:
      tags: [service]
      operationId: getReady
      summary: Readiness probe
      description: |
        200 `ready` while the server takes work; 503 `draining` from SIGTERM on (during the shutdown delay,
        while it still serves, so that load balancers stop routing here first, and during the drain), and 503
        `busy` while more frame chunks wait for a worker than `--ready-queue-threshold` (default: half of
        `--queue-capacity`, 2048 chunks: with 2 workers a request takes 8, so about 256 requests queued). It
        asks nothing of the workers. Also on the admin listener with `--admin-port`. Never needs a token.
      security: []
      responses:
        '200':
          description: Ready for work.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ReadyOk'
              example:
                status: ready
                queue_depth: 0
                queue_threshold: 2048
        '503':
          description: 'Not ready: shutting down after SIGTERM (`draining`) or with more work queued than the threshold (`busy`).'
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ReadyNot'
              example:
                status: draining
                queue_depth: 0
                queue_threshold: 2048
  /healthz:
    servers:
      - url: /
    get:
      tags: [service]
      operationId: getHealth
      summary: Liveness
      description: |
        Kept as before `/livez` and `/readyz` existed: answers as soon as the server listens (the model is
        loaded before that), 200 while it serves, 503 from SIGTERM on (during the shutdown delay, when new
        connections are still accepted, and during the drain, when only kept-alive connections reach it).
        Never needs a token, whatever the server's configuration. Also on the admin listener with
        `--admin-port`.
      security: []
      responses:
        '200':
          description: The server is up.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/HealthOk'
              example:
                status: ok
                model: LEMMM
                muscles: 43
                threads: 2
        '503':
          description: 'The server is shutting down after SIGTERM (or SIGINT): during the shutdown delay it still serves, then it drains (requests in flight complete, new connections are refused).'
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/HealthDraining'
              example:
                status: draining
                model: LEMMM
                muscles: 43
                threads: 2
  /model:
    get:
      tags: [service]
      operationId: getModel
      summary: The model description
      description: The loaded model's coordinates with their ranges and its 43 muscles with parameters.
      responses:
        '200':
          description: The model.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ModelDescription'
              examples:
                bundled_model:
                  $ref: '#/components/examples/BundledModel'
        '401':
          $ref: '#/components/responses/Unauthorized'
    post:
      tags: [service]
      operationId: postModel
      summary: The model of a subject
      description: |
        The model scaled to a subject (see `Subject`), described as `GET /model` describes the server's own,
        with each muscle's scaled parameters (L_o^M, L_s^T, F_o^M with strength scaling) and a `subject`
        block of the factors used, for the side asked (`r` default). A subject's model is derived once and
        kept (an LRU of 32), whether by this call or a compute request.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ModelQuery'
      responses:
        '200':
          description: The subject's model.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ModelDescription'
        '400':
          $ref: '#/components/responses/MalformedJson'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidTrial'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
  /trials/winter_gait.json:
    get:
      tags: [service]
      operationId: getBundledTrial
      summary: The bundled trial
      description: The thesis' sample gait trial (69 frames of Winter's gait), as the server's `data/trials/winter_gait.json`, a valid request body of every compute endpoint.
      responses:
        '200':
          description: The trial.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ForcesTrial'
        '401':
          $ref: '#/components/responses/Unauthorized'
  /metrics:
    servers:
      - url: /
    get:
      tags: [service]
      operationId: getMetrics
      summary: Prometheus metrics
      description: |
        The server's counters and gauges in the Prometheus text exposition format 0.0.4, one `# HELP` and
        one `# TYPE` line per family:

        | family | type | labels | unit |
        |---|---|---|---|
        | `lemmm_http_requests_total` | counter | `route`, `status` | requests |
        | `lemmm_http_request_duration_seconds` | histogram (`le` 0.0005 to 120, `+Inf`) | `route` | s, from the request's first byte parsed to its response written |
        | `lemmm_frames_computed_total` | counter | `route` | frames of successful requests |
        | `lemmm_frames_processed_total` | counter | | frames, counted as each finishes (progress of long requests) |
        | `lemmm_solver_frames_total` | counter | `status` (`optimal`, `infeasible`, `iteration_limit`, `solver_failure`) | frames of `/forces` |
        | `lemmm_request_body_bytes_in_flight` | gauge | | bytes of request bodies held now, across connections |
        | `lemmm_http_requests_in_flight` | gauge | | requests (this one included) |
        | `lemmm_worker_queue_depth` | gauge | | frame chunks waiting |
        | `lemmm_worker_queue_capacity` | gauge | | frame chunks (`--queue-capacity`) |
        | `lemmm_worker_threads` | gauge | | threads (`--threads`) |
        | `lemmm_worker_busy` | gauge | | workers computing now |
        | `lemmm_worker_busy_seconds_total` | counter | | s of worker time spent computing |
        | `lemmm_worker_utilization` | gauge | | 1, busy fraction of worker time since start |
        | `lemmm_draining` | gauge | | 1 once SIGTERM was received (the shutdown delay and the drain), else 0 |
        | `lemmm_build_info` | gauge | `version`, `api_version`, `git_commit`, `model`, `model_sha256` | always 1: the build and the model file served |
        | `lemmm_ipopt_lane_busy` | gauge | | 1 while the Ipopt lane solves (absent with `--solvers dual_newton`) |
        | `lemmm_ipopt_lane_queue_depth` | gauge | | frame chunks of solver-ipopt requests waiting for the lane |
        | `process_resident_memory_bytes` | gauge | | bytes (VmRSS) |
        | `lemmm_process_peak_resident_memory_bytes` | gauge | | bytes (VmHWM) |
        | `process_start_time_seconds` | gauge | | s since the Unix epoch |

        `route` is one of the paths of this document (a `/v1/` path counts under its unversioned alias: the
        label of `/v1/forces` is `/forces`), or `other` for any other path (never the raw path, so the label
        set is bounded); `status` is the HTTP status code answered. With `--admin-port`, the admin listener
        serves this too (its own scrapes are counted with the rest). A histogram's `_bucket`
        series are cumulative and its `le="+Inf"` bucket equals its `_count`.
      responses:
        '200':
          description: The metrics, as text.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            Content-Encoding:
              $ref: '#/components/headers/Content-Encoding'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            text/plain:
              schema:
                description: 'Prometheus text format 0.0.4 (`Content-Type: text/plain; version=0.0.4; charset=utf-8`).'
                type: string
                pattern: '^# HELP lemmm_http_requests_total '
              example: |
                # HELP lemmm_http_requests_total HTTP requests answered, by route and status code.
                # TYPE lemmm_http_requests_total counter
                lemmm_http_requests_total{route="/forces",status="200"} 12
                lemmm_http_requests_total{route="/healthz",status="200"} 3
                # HELP lemmm_http_request_duration_seconds Time from the request's first byte being parsed to its response being written, by route.
                # TYPE lemmm_http_request_duration_seconds histogram
                lemmm_http_request_duration_seconds_bucket{route="/forces",le="0.0005"} 0
                lemmm_http_request_duration_seconds_bucket{route="/forces",le="0.01"} 3
                lemmm_http_request_duration_seconds_bucket{route="/forces",le="0.1"} 12
                lemmm_http_request_duration_seconds_bucket{route="/forces",le="120"} 12
                lemmm_http_request_duration_seconds_bucket{route="/forces",le="+Inf"} 12
                lemmm_http_request_duration_seconds_sum{route="/forces"} 0.412
                lemmm_http_request_duration_seconds_count{route="/forces"} 12
                # HELP lemmm_frames_computed_total Frames computed for successful requests, by route.
                # TYPE lemmm_frames_computed_total counter
                lemmm_frames_computed_total{route="/forces"} 828
                # HELP lemmm_worker_queue_capacity Frame chunks the queue holds before requests are refused with 503.
                # TYPE lemmm_worker_queue_capacity gauge
                lemmm_worker_queue_capacity 4096
                # HELP lemmm_draining 1 once SIGTERM was received and the server is draining.
                # TYPE lemmm_draining gauge
                lemmm_draining 0
        '401':
          $ref: '#/components/responses/Unauthorized'
  /openapi.yaml:
    get:
      tags: [service]
      operationId: getOpenApi
      summary: This contract
      description: The OpenAPI document, embedded in the server at build time from `api/openapi.yaml`.
      responses:
        '200':
          description: The OpenAPI 3.1 document, as YAML (never compressed).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
            Access-Control-Expose-Headers:
              $ref: '#/components/headers/Access-Control-Expose-Headers'
            Vary:
              $ref: '#/components/headers/Vary'
          content:
            application/yaml:
              schema:
                type: string
                pattern: '^openapi: 3\.1\.'
              example: |
                openapi: 3.1.0
                info:
                  title: lemmm HTTP API
                  ...
        '401':
          $ref: '#/components/responses/Unauthorized'

  /:
    servers:
      - url: /
    get:
      tags: [web]
      operationId: getWebApp
      summary: The web app
      description: |
        The clinic web app's page: load a trial (OpenSim files, a JSON trial, the thesis' input file or
        the bundled trial), set up and run `POST /forces`, see and download the results. It loads
        `/app.js` and `/app.css` and requests nothing from any other origin: the
        `Content-Security-Policy` allows only this server. `/?trial=bundled` opens it with the bundled
        trial run. Never needs a token (the page asks for one when the server requires it and sends it,
        kept in the page's memory only, with its API requests).
        Embedded in the server at build time; sent uncompressed, with a strong `ETag` (a hash of the
        bytes) and `Cache-Control: no-cache`, so that a browser revalidates and gets 304 while unchanged.
      security: []
      parameters:
        - name: If-None-Match
          in: header
          required: false
          description: An `ETag` of an earlier answer (or a list of them, or `*`); when it matches, the answer is 304 without a body.
          schema:
            type: string
      responses:
        '200':
          description: The file.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            ETag:
              $ref: '#/components/headers/ETag'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
            Content-Security-Policy:
              $ref: '#/components/headers/Content-Security-Policy'
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
          content:
            text/html:
              schema:
                description: '`Content-Type: text/html; charset=utf-8`.'
                type: string
        '304':
          description: Not modified (`If-None-Match` named this `ETag`); no body.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            ETag:
              $ref: '#/components/headers/ETag'
  /app.js:
    servers:
      - url: /
    get:
      tags: [web]
      operationId: getWebAppScript
      summary: The web app's script
      description: |
        The web app's code (one ES module, bundled at build time from the repository's `web/src`).
        Embedded in the server at build time; sent uncompressed, with a strong `ETag` (a hash of the
        bytes) and `Cache-Control: no-cache`, so that a browser revalidates and gets 304 while unchanged.
      security: []
      parameters:
        - name: If-None-Match
          in: header
          required: false
          description: An `ETag` of an earlier answer (or a list of them, or `*`); when it matches, the answer is 304 without a body.
          schema:
            type: string
      responses:
        '200':
          description: The file.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            ETag:
              $ref: '#/components/headers/ETag'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
            Content-Security-Policy:
              $ref: '#/components/headers/Content-Security-Policy'
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
          content:
            text/javascript:
              schema:
                description: '`Content-Type: text/javascript; charset=utf-8`.'
                type: string
        '304':
          description: Not modified (`If-None-Match` named this `ETag`); no body.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            ETag:
              $ref: '#/components/headers/ETag'
  /app.css:
    servers:
      - url: /
    get:
      tags: [web]
      operationId: getWebAppStyles
      summary: The web app's styles
      description: |
        The web app's style sheet.
        Embedded in the server at build time; sent uncompressed, with a strong `ETag` (a hash of the
        bytes) and `Cache-Control: no-cache`, so that a browser revalidates and gets 304 while unchanged.
      security: []
      parameters:
        - name: If-None-Match
          in: header
          required: false
          description: An `ETag` of an earlier answer (or a list of them, or `*`); when it matches, the answer is 304 without a body.
          schema:
            type: string
      responses:
        '200':
          description: The file.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            ETag:
              $ref: '#/components/headers/ETag'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
            Content-Security-Policy:
              $ref: '#/components/headers/Content-Security-Policy'
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
          content:
            text/css:
              schema:
                description: '`Content-Type: text/css; charset=utf-8`.'
                type: string
        '304':
          description: Not modified (`If-None-Match` named this `ETag`); no body.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            X-Lemmm-Version:
              $ref: '#/components/headers/X-Lemmm-Version'
            ETag:
              $ref: '#/components/headers/ETag'

components:
  parameters:
    TableFormat:
      name: format
      in: query
      required: false
      description: '`json` (the default), or one quantity as a table: `csv` (text/csv) or `sto` (an OpenSim Storage file, text/x-opensim-storage). Wins over `Accept`.'
      schema:
        type: string
        enum: [json, csv, sto]
    TableQuantity:
      name: quantity
      in: query
      required: false
      description: 'With a table format: the quantity (any output key the endpoint computes but `state`; default `force` for /forces, `mt_length` for /geometry, `static_force` for /muscle-state). A table computes only it.'
      schema:
        $ref: '#/components/schemas/Quantity'
    TableCoordinate:
      name: coordinate
      in: query
      required: false
      description: With `quantity=moment_arms`, the coordinate (a muscle that does not cross it has 0).
      schema:
        $ref: '#/components/schemas/CoordinateId'
    TableComponent:
      name: component
      in: query
      required: false
      description: With `quantity=moment_vectors`, the component.
      schema:
        type: string
        enum: [hip_x, hip_y, hip_z, knee_z, ankle_z, subtalar_x]
  schemas:
    # ------------------------------------------------------------------ identifiers
    CoordinateId:
      description: A generalized coordinate of Table 4.3 that a trial may give.
      type: string
      enum: [hip_flexion, hip_adduction, hip_rotation, knee_angle, ankle_angle, subtalar_angle, mtp_angle]
    TorqueCoordinateId:
      description: A coordinate whose torque the static optimization can constrain (all but `mtp_angle`).
      type: string
      enum: [hip_flexion, hip_adduction, hip_rotation, knee_angle, ankle_angle, subtalar_angle]
    MuscleId:
      description: A muscle id, in the thesis' order 1-43 (see the API description for the numbers).
      type: string
      enum: [glut_med1, glut_med2, glut_med3, glut_min1, glut_min2, glut_min3, glut_max1, glut_max2,
             glut_max3, add_mag1, add_mag2, add_mag3, add_long, add_brev, pect, iliacus, psoas, quad_fem,
             gem, peri, rect_fem, semimem, semiten, bifemlh, grac, sar, tfl, vas_med, vas_int, vas_lat,
             bifemsh, med_gas, lat_gas, soleus, tib_post, tib_ant, flex_dig, flex_hal, per_brev, per_long,
             per_tert, ext_dig, ext_hal]
    SideId:
      description: 'A leg: `r` (right) or `l` (left), the suffix of OpenSim''s names without the underscore.'
      type: string
      enum: [r, l]
    SuffixedCoordinateId:
      description: 'A coordinate id with OpenSim''s side suffix (`knee_angle_l`).'
      type: string
      pattern: '^(hip_flexion|hip_adduction|hip_rotation|knee_angle|ankle_angle|subtalar_angle|mtp_angle)_(r|l)$'
    SuffixedMuscleId:
      description: 'A muscle id with OpenSim''s side suffix (`glut_med1_r`), in two-leg responses.'
      type: string
      pattern: '^(glut_med1|glut_med2|glut_med3|glut_min1|glut_min2|glut_min3|glut_max1|glut_max2|glut_max3|add_mag1|add_mag2|add_mag3|add_long|add_brev|pect|iliacus|psoas|quad_fem|gem|peri|rect_fem|semimem|semiten|bifemlh|grac|sar|tfl|vas_med|vas_int|vas_lat|bifemsh|med_gas|lat_gas|soleus|tib_post|tib_ant|flex_dig|flex_hal|per_brev|per_long|per_tert|ext_dig|ext_hal)_(r|l)$'
    Quantity:
      description: |
        A per-muscle quantity that `outputs` can select (see `MuscleQuantities` for their definitions).
        Geometry: `mt_length`, `mt_shortening_velocity`, `moment_arms`, `moment_vectors`. Muscle state:
        `fiber_length`, `tendon_length`, `tendon_strain`, `pennation_angle`, `fiber_shortening_velocity`,
        `static_force`, `tendon_force`, `dynamic_force`, `state`. Forces: `force`, `activation`.
      type: string
      enum: [mt_length, mt_shortening_velocity, moment_arms, moment_vectors, fiber_length, tendon_length,
             tendon_strain, pennation_angle, fiber_shortening_velocity, static_force, tendon_force,
             dynamic_force, state, force, activation]
    GeometryQuantity:
      description: The quantities that `POST /geometry` computes.
      type: string
      enum: [mt_length, mt_shortening_velocity, moment_arms, moment_vectors]
    MuscleStateQuantity:
      description: The quantities that `POST /muscle-state` computes.
      type: string
      enum: [mt_length, mt_shortening_velocity, moment_arms, moment_vectors, fiber_length, tendon_length,
             tendon_strain, pennation_angle, fiber_shortening_velocity, static_force, tendon_force,
             dynamic_force, state]

    # ------------------------------------------------------------------ requests
    InputSeries:
      description: One finite number per `time` entry (a length mismatch is a 422 at the series' pointer).
      type: array
      minItems: 1
      items:
        type: number
    TorqueInputSeries:
      description: |
        One torque (N m) per `time` entry, each of magnitude at most 1e5 N m (a larger one is a 422 at
        `/torques/<id>/<i>`).
      type: array
      minItems: 1
      items:
        type: number
        minimum: -100000
        maximum: 100000
    SpeedLimitRad:
      description: |
        The speed limit with angles in rad: every given speed of magnitude at most 1000 rad/s (a larger
        one is a 422 at `/speeds/<id>/<i>`).
      type: object
      additionalProperties:
        type: array
        items:
          type: number
          minimum: -1000
          maximum: 1000
    SpeedLimitDeg:
      description: |
        The speed limit with `units.angle` `deg`: every given speed of magnitude at most 1000 rad/s, that
        is 57295.78 deg/s (a larger one is a 422 at `/speeds/<id>/<i>`).
      type: object
      additionalProperties:
        type: array
        items:
          type: number
          minimum: -57295.77951308232
          maximum: 57295.77951308232
    CoordinateInputs:
      description: |
        Series keyed by coordinate id. A coordinate left out is zero. Unknown keys are a 422 at
        `/<block>/<key>`. **Both legs:** the ids may carry OpenSim's side suffix (`hip_flexion_r`,
        `knee_angle_l`); the request then computes each side present (a side is present when one of its
        coordinates, speeds or torques is given), and the response suffixes its keys and muscle ids and keys
        `frames`, `gait_cycle_percent`, `stance` and `emg_timing` by side. Unsuffixed ids mean the right
        leg, as always; one request uses one naming (mixing them is a 422 at the first suffixed key). Both
        legs use the one right-leg model: in OpenSim's gait2392 conventions, which the thesis shares, a
        positive coordinate or torque means the same anatomical motion on either side.
      type: object
      additionalProperties: false
      patternProperties:
        '^(hip_flexion|hip_adduction|hip_rotation|knee_angle|ankle_angle|subtalar_angle|mtp_angle)_(r|l)$':
          $ref: '#/components/schemas/InputSeries'
      properties:
        hip_flexion:
          $ref: '#/components/schemas/InputSeries'
        hip_adduction:
          $ref: '#/components/schemas/InputSeries'
        hip_rotation:
          $ref: '#/components/schemas/InputSeries'
        knee_angle:
          $ref: '#/components/schemas/InputSeries'
        ankle_angle:
          $ref: '#/components/schemas/InputSeries'
        subtalar_angle:
          $ref: '#/components/schemas/InputSeries'
        mtp_angle:
          $ref: '#/components/schemas/InputSeries'
    TorqueInputs:
      description: |
        Joint torques (generalized forces, N m, with the coordinate's sign, as OpenSim's inverse dynamics
        reports them) keyed by torque coordinate id, each of magnitude at most 1e5 N m. Coordinates without
        a torque are not constrained. Validated by every endpoint (limit included), used only by `/forces`.
        `mtp_angle` or any other key is a 422 at `/torques/<key>`. The ids may carry the side suffix
        (`knee_angle_l`), as in `CoordinateInputs`.
      type: object
      additionalProperties: false
      patternProperties:
        '^(hip_flexion|hip_adduction|hip_rotation|knee_angle|ankle_angle|subtalar_angle)_(r|l)$':
          $ref: '#/components/schemas/TorqueInputSeries'
      properties:
        hip_flexion:
          $ref: '#/components/schemas/TorqueInputSeries'
        hip_adduction:
          $ref: '#/components/schemas/TorqueInputSeries'
        hip_rotation:
          $ref: '#/components/schemas/TorqueInputSeries'
        knee_angle:
          $ref: '#/components/schemas/TorqueInputSeries'
        ankle_angle:
          $ref: '#/components/schemas/TorqueInputSeries'
        subtalar_angle:
          $ref: '#/components/schemas/TorqueInputSeries'
    Units:
      description: Units of the request's angles; torques are always N m and time s.
      type: object
      additionalProperties: false
      properties:
        angle:
          description: Unit of `coordinates` (rad or deg) and `speeds` (rad/s or deg/s).
          type: string
          enum: [rad, deg]
          default: rad
    Criterion:
      description: |
        The static optimization's criterion. `activation`: Σ (F_i/F^dyn_i)^p (Pedotti, the thesis'
        Eq. 4.39); `stress`: Σ (F_i/F_o^M_i)^p; `minmax`: minimise the largest F_i/F^dyn_i (takes no
        exponent: giving one is a 422 at `/options/criterion/exponent`).
      type: object
      additionalProperties: false
      properties:
        type:
          type: string
          enum: [activation, stress, minmax]
          default: activation
        exponent:
          description: The exponent p (1).
          type: number
          minimum: 1
          maximum: 10
          default: 2
      if:
        required: [type]
        properties:
          type:
            const: minmax
      then:
        properties:
          exponent: false
    Reserves:
      description: |
        Reserve actuators: each constrained coordinate gets an ideal torque actuator τ_q whose cost
        (τ_q / optimal_torque_Nm)^p joins the objective (as OpenSim's CoordinateActuator). `true`/`false`
        switch them on/off with the default optimal torque; an object switches them on unless it says
        `"enabled": false`. Default: off.
      oneOf:
        - type: boolean
        - type: object
          additionalProperties: false
          properties:
            enabled:
              type: boolean
              default: true
            optimal_torque_Nm:
              description: Optimal torque of every reserve actuator (N m), from 0.001 to 10000.
              type: number
              minimum: 0.001
              maximum: 10000
              default: 1
    Options:
      description: |
        Options of the static optimization. Validated by every endpoint, used only by `/forces` (elsewhere
        a non-empty object adds an `options_ignored` warning). Unknown keys are a 422 at `/options/<key>`.
      type: object
      additionalProperties: false
      properties:
        criterion:
          $ref: '#/components/schemas/Criterion'
        solver:
          description: '`dual_newton` (default; a dual Newton method, each iteration a 6x6 solve) or `ipopt` (the reference solver, exact derivatives).'
          type: string
          enum: [dual_newton, ipopt]
          default: dual_newton
        reserves:
          $ref: '#/components/schemas/Reserves'
    TableText:
      description: |
        One quantity as a table: rows are the frames (the first column `time`, s), columns the muscles (ids;
        two legs: `glut_med1_r` ... `ext_hal_r`, then the `_l` ones). CSV: a header row, then the rows.
        OpenSim Storage: the header OpenSim's `Storage` class expects (the name, `version=1`, `nRows`,
        `nColumns`, `inDegrees=no`, a line naming the units, `endheader`), then the tab-separated column names
        and rows. Numbers are the shortest text that reads back as the same double.
      type: string
    MultipartTrial:
      description: |
        A trial as files (`multipart/form-data`, at most 8 parts; the body limit applies to the whole
        request): `kinematics`, an OpenSim IK `.mot` (or any Storage file of coordinates, OpenSim's names
        with `_r`/`_l` or lemmm's ids; `inDegrees=yes` is converted), and `kinetics`, an ID `.sto` of
        `<coordinate>_moment` columns (required by `/forces`); or `thesis`, the thesis' Appendix H input
        file, instead of both. Optional `options`: a JSON object with the body's keys `options`, `outputs`,
        `events`, `subject`; optional `subject`: an OpenSim ScaleSet file (or the JSON of `Subject`). IK
        and ID rows whose times agree within 1e-4 s are one frame (ID values used as they are); a kinematics
        row without a partner is a 422 naming both times. Columns beyond the model are ignored and listed in
        a `columns_ignored` warning. A malformed file is a 422 whose item names the part, line and column.
        docs/formats.md gives every rule.
      type: object
      additionalProperties: false
      properties:
        kinematics:
          type: string
          format: binary
        kinetics:
          type: string
          format: binary
        thesis:
          type: string
          format: binary
        options:
          type: string
          description: A JSON object with keys options, outputs, events and subject.
        subject:
          type: string
          format: binary
    ScaleFactors:
      description: Segment scale factors [sx, sy, sz] in the segment's own frame, each in [0.5, 2].
      type: array
      minItems: 3
      maxItems: 3
      items:
        type: number
        minimum: 0.5
        maximum: 2
    Subject:
      description: |
        The subject the model is scaled to, with OpenSim's Scale tool semantics (DESIGN section 6a; points and
        joint locations times their body's factors, knee translations by the femur's and tibia's, L_o^M and
        L_s^T by L^MT(scaled)/L^MT(nominal) at the default pose). Exactly one of `scale_set` (the text of an
        OpenSim ScaleSet file; segments beyond the model are ignored with a warning, `apply` false means 1,
        a malformed file is a 422 naming its line), `scale_factors` (gait2392 segment names: `pelvis`,
        `femur_r|l`, `tibia_r|l`, `patella_r|l` (absent: the tibia's), `talus_r|l`, `calcn_r|l`, `toes_r|l`)
        or `height_m` (a uniform factor height / 1.8 m). `strength` `mass` multiplies F_o^M by
        (`mass_kg` / 75.16 kg)^(2/3); `none` (default) leaves it. Each leg uses its own side's factors.
      type: object
      additionalProperties: false
      properties:
        scale_set:
          type: string
        scale_factors:
          type: object
          additionalProperties:
            $ref: '#/components/schemas/ScaleFactors'
        height_m:
          type: number
          minimum: 0.9
          maximum: 3.6
        mass_kg:
          type: number
          exclusiveMinimum: 0
          maximum: 500
        strength:
          type: string
          enum: [none, mass]
          default: none
    ModelQuery:
      description: 'POST /model: the subject whose model to describe, and the side (`r` default).'
      type: object
      additionalProperties: false
      required: [subject]
      properties:
        subject:
          $ref: '#/components/schemas/Subject'
        side:
          $ref: '#/components/schemas/SideId'
    GaitEvents:
      description: |
        Gait events of the trial (s): `heel_strike` (at least two, strictly increasing) and `toe_off`
        (optional; strictly increasing, at most one between two heel strikes; used for the stance/swing
        split). Events may lie outside the trial's time range (a cycle can extend beyond a recording). For
        two legs the keys carry the side suffix (`heel_strike_l`); unsuffixed keys are the right leg's, and
        events of a side the request does not have are a 422. Each bad event is a 422 at its pointer
        (`/events/heel_strike/1`). With events the response gives `gait_cycle_percent` per frame (0 at each
        heel strike, ((t − hs_k)/(hs_{k+1} − hs_k))·100 between two, the first and last cycle's periods
        extended outwards, so every frame has a value in [0, 100)), `stance` with toe-offs, and `/forces`
        the `emg_timing` block.
      type: object
      additionalProperties: false
      patternProperties:
        '^(heel_strike|toe_off)(_r|_l)?$':
          type: array
          items:
            type: number
    Trial:
      description: |
        A trial: `time` and per-coordinate series, each with one value per `time` entry. Unknown keys at
        any level are a 422 at their pointer. Every value must be a finite number (pointer of the element;
        a number beyond the range of double precision, such as `1e400`, is a 422 at its pointer too, but
        reported alone, since the body is not read any further).

        **Input limits** (far beyond human motion; they keep every computed quantity finite), each a 422 at
        the pointer of the offending value: |`time`| ≤ 1e6 s and consecutive times at least 1e-6 s apart
        (`/time/<i>` of the later one); |speed| ≤ 1000 rad/s, in the request's unit (57295.78 deg/s with
        `units.angle` `deg`; film-plane rates as given; speeds derived from the coordinates are not limited)
        (`/speeds/<id>/<i>`); |torque| ≤ 1e5 N m (`/torques/<id>/<i>`). The schema states these limits
        except the time step.

        Validation rules the schema cannot express, each a 422: `time` strictly increasing (pointer
        `/time/<i>` of every sample that is not later than the one before it); the minimum time step (see
        above); every series as long as `time` (pointer of the series); each given coordinate within the
        model's range (`GET /model` `coordinates[].range_rad`, after conversion to radians and, for film
        angles, to the joint convention; pointer of the element; film-plane angles must lie strictly within
        ±90°); a speed only for a coordinate that `coordinates` gives (`/speeds/<id>`); with a single frame,
        a speed for every given coordinate (`/speeds/<id>`). The rules that depend on `time` (series
        lengths, the limits of `time`, coordinate ranges, the single-frame speeds) are checked only once
        `time` is a valid, strictly increasing series; until then only the problems of `time` itself are
        listed for them.
      type: object
      additionalProperties: false
      required: [time]
      properties:
        time:
          description: |
            Times of the frames (s), strictly increasing, at least one; each of magnitude at most 1e6 s, and
            consecutive times at least 1e-6 s apart. At most `--max-frames` entries (default 100000): a longer
            `time` is a 413 `Too many frames` at `/time`, before anything else of the trial is checked.
          type: array
          minItems: 1
          items:
            type: number
            minimum: -1000000
            maximum: 1000000
        units:
          $ref: '#/components/schemas/Units'
        foot_angles:
          description: |
            Convention of `ankle_angle`, `subtalar_angle` and `mtp_angle` (and their speeds): `joint`
            (θ6..θ8 directly, as OpenSim reports them) or `film` (the thesis' film-plane angles α,
            converted by Eqs. 4.1-4.3, rates with the exact derivative of θ = atan(k tan α)).
            Responses always use the joint convention.
          type: string
          enum: [joint, film]
          default: joint
        coordinates:
          description: Joint angles (rad or deg per `units.angle`); a coordinate left out is zero.
          $ref: '#/components/schemas/CoordinateInputs'
        speeds:
          description: |
            Coordinate rates (rad/s or deg/s per `units.angle`). Optional: the speed of a given coordinate
            that has none is derived from the coordinates along `time` (natural cubic spline, film angles
            differentiated as film angles then converted), which the response reports in `speeds_derived`
            and a `speeds_derived` warning. A single-frame trial must give the speed of every coordinate it
            gives. Each given speed is of magnitude at most 1000 rad/s (57295.78 deg/s), in the request's
            unit (see `SpeedLimitRad`, `SpeedLimitDeg`).
          $ref: '#/components/schemas/CoordinateInputs'
        torques:
          $ref: '#/components/schemas/TorqueInputs'
        outputs:
          description: |
            The per-muscle quantities to return, in any order (duplicates are ignored; responses list them
            in the canonical order of `Quantity`). An empty array returns no per-muscle quantity. A name
            the endpoint does not compute is a 422 at `/outputs/<i>`.
          type: array
          items:
            $ref: '#/components/schemas/Quantity'
        options:
          $ref: '#/components/schemas/Options'
        events:
          $ref: '#/components/schemas/GaitEvents'
        subject:
          $ref: '#/components/schemas/Subject'
      # The speed limit (1000 rad/s) in the unit of the request's angles.
      if:
        required: [units]
        properties:
          units:
            required: [angle]
            properties:
              angle:
                const: deg
      then:
        properties:
          speeds:
            $ref: '#/components/schemas/SpeedLimitDeg'
      else:
        properties:
          speeds:
            $ref: '#/components/schemas/SpeedLimitRad'
    GeometryTrial:
      description: A trial for `POST /geometry`; `outputs` takes geometry quantities only.
      allOf:
        - $ref: '#/components/schemas/Trial'
        - properties:
            outputs:
              items:
                $ref: '#/components/schemas/GeometryQuantity'
    MuscleStateTrial:
      description: A trial for `POST /muscle-state`; `outputs` takes geometry and muscle-state quantities.
      allOf:
        - $ref: '#/components/schemas/Trial'
        - properties:
            outputs:
              items:
                $ref: '#/components/schemas/MuscleStateQuantity'
    ForcesTrial:
      description: |
        A trial for `POST /forces`: `torques` is required (missing or `{}`: a 422 at `/torques`).
      allOf:
        - $ref: '#/components/schemas/Trial'
        - required: [torques]
          properties:
            torques:
              minProperties: 1

    # ------------------------------------------------------------------ responses: common parts
    Series:
      description: One finite number per frame.
      type: array
      minItems: 1
      items:
        type: number
    ResponseModel:
      description: The model that computed the response.
      type: object
      additionalProperties: false
      required: [name, muscles]
      properties:
        name:
          description: The model's name (`LEMMM`).
          type: string
        muscles:
          description: Number of muscles (1).
          type: integer
          const: 43
    ResponseUnits:
      description: |
        The unit of every series in the response: `time`, `coordinates`, `speeds`, each per-muscle
        quantity the response carries (keyed by quantity name; `1` is dimensionless) and, for `/forces`,
        the `frames.*` series.
      type: object
      additionalProperties: false
      required: [time, coordinates, speeds]
      properties:
        time:
          const: s
        coordinates:
          const: rad
        speeds:
          const: rad/s
        gait_cycle_percent:
          description: 'Present exactly when `gait_cycle_percent` is (the request gave events).'
          const: '%'
        mt_length:
          const: m
        mt_shortening_velocity:
          const: m/s
        moment_arms:
          const: m
        moment_vectors:
          const: m
        fiber_length:
          const: m
        tendon_length:
          const: m
        tendon_strain:
          const: '1'
        pennation_angle:
          const: rad
        fiber_shortening_velocity:
          const: m/s
        static_force:
          const: N
        tendon_force:
          const: N
        dynamic_force:
          const: N
        state:
          const: '1'
        force:
          const: N
        activation:
          const: '1'
        frames.objective:
          const: '1'
        frames.max_activation:
          const: '1'
        frames.residuals:
          const: N m
        frames.reserve_torques:
          description: Present exactly when `frames.reserve_torques` is, i.e. when `options.reserves` is enabled.
          const: N m
    JointCoordinates:
      description: |
        The coordinates as computed, in the joint convention (film angles converted), in rad, with the
        patella angle θ5 derived from `knee_angle` (Fig. A.5). Coordinates the trial left out are zero.
      type: object
      additionalProperties: false
      required: [hip_flexion, hip_adduction, hip_rotation, knee_angle, ankle_angle, subtalar_angle, mtp_angle,
                 patella_angle]
      properties:
        hip_flexion:
          $ref: '#/components/schemas/Series'
        hip_adduction:
          $ref: '#/components/schemas/Series'
        hip_rotation:
          $ref: '#/components/schemas/Series'
        knee_angle:
          $ref: '#/components/schemas/Series'
        ankle_angle:
          $ref: '#/components/schemas/Series'
        subtalar_angle:
          $ref: '#/components/schemas/Series'
        mtp_angle:
          $ref: '#/components/schemas/Series'
        patella_angle:
          $ref: '#/components/schemas/Series'
    SidedJointCoordinates:
      description: |
        Two-leg responses: the coordinates of `JointCoordinates` of every side, keyed with the side suffix
        (`knee_angle_r`, `patella_angle_l`, ...).
      type: object
      additionalProperties: false
      minProperties: 8
      maxProperties: 16
      patternProperties:
        '^(hip_flexion|hip_adduction|hip_rotation|knee_angle|ankle_angle|subtalar_angle|mtp_angle|patella_angle)_(r|l)$':
          $ref: '#/components/schemas/Series'
    JointSpeeds:
      description: |
        The coordinate rates used (rad/s, joint convention), given or derived (see `speeds_derived`), with
        the patella's rate; zero for coordinates the trial left out.
      $ref: '#/components/schemas/JointCoordinates'
    SpeedsDerived:
      description: Present only when some speeds were derived from the coordinates.
      type: object
      additionalProperties: false
      required: [coordinates, method]
      properties:
        coordinates:
          description: 'The coordinates whose speeds were derived, in coordinate order (suffixed, side by side, in two-leg responses).'
          type: array
          minItems: 1
          uniqueItems: true
          items:
            oneOf:
              - $ref: '#/components/schemas/CoordinateId'
              - $ref: '#/components/schemas/SuffixedCoordinateId'
        method:
          description: How they were derived (prose).
          type: string
    MomentArms:
      description: |
        Generalized moment arms r_q = −∂L^MT/∂q (m), one series per coordinate the muscle crosses
        (`GET /model` `muscles[].coordinates`; it has exactly zero moment arm on the others), with the
        patella angle and knee translations differentiated through `knee_angle`. Positive r_q: tension
        tends to increase q (hip flexors: + `hip_flexion`; vasti: + `knee_angle`; soleus: − `ankle_angle`).
      type: object
      minProperties: 1
      propertyNames:
        $ref: '#/components/schemas/CoordinateId'
      additionalProperties:
        $ref: '#/components/schemas/Series'
    MomentVectors:
      description: |
        The thesis' muscle moment vectors ma = r × û (m; Section 4.1.5, output files MAhipx/y/z, MAknee,
        MAankz, MAankx), for the joints the muscle crosses: `hip_x`, `hip_y`, `hip_z` in pelvis axes about
        the femur origin; `knee_z` in femur axes about the tibia origin; `ankle_z` and `subtalar_x`, the z
        and x components of one vector about the talus origin in tibia axes. The MTP has none.
      type: object
      additionalProperties: false
      minProperties: 1
      dependentRequired:
        hip_x: [hip_y, hip_z]
        hip_y: [hip_x, hip_z]
        hip_z: [hip_x, hip_y]
        ankle_z: [subtalar_x]
        subtalar_x: [ankle_z]
      properties:
        hip_x:
          $ref: '#/components/schemas/Series'
        hip_y:
          $ref: '#/components/schemas/Series'
        hip_z:
          $ref: '#/components/schemas/Series'
        knee_z:
          $ref: '#/components/schemas/Series'
        ankle_z:
          $ref: '#/components/schemas/Series'
        subtalar_x:
          $ref: '#/components/schemas/Series'
    MuscleQuantities:
      description: |
        The per-muscle quantities a response carries: exactly those of the request's `outputs` (or the
        endpoint's default), all SI.
      type: object
      additionalProperties: false
      properties:
        mt_length:
          description: 'L^MT (m): musculotendon length along the muscle path (Eq. 4.4), with the conditional wrapping points switched by knee angle.'
          $ref: '#/components/schemas/Series'
        mt_shortening_velocity:
          description: 'V^MT = −dL^MT/dt = Σ_q r_q q̇ (m/s), shortening positive.'
          $ref: '#/components/schemas/Series'
        moment_arms:
          $ref: '#/components/schemas/MomentArms'
        moment_vectors:
          $ref: '#/components/schemas/MomentVectors'
        fiber_length:
          description: 'L^M (m): fiber length from the fiber-tendon equilibrium (Eqs. 4.30, 4.35) at full activation.'
          $ref: '#/components/schemas/Series'
        tendon_length:
          description: 'L^T (m): tendon length.'
          $ref: '#/components/schemas/Series'
        tendon_strain:
          description: '(L^T − L_s^T)/L_s^T (1), Eq. 3.6.'
          $ref: '#/components/schemas/Series'
        pennation_angle:
          description: 'α (rad): pennation angle at constant muscle thickness (Eqs. 4.27-4.28).'
          $ref: '#/components/schemas/Series'
        fiber_shortening_velocity:
          description: 'V^M (m/s), shortening positive, from V^MT by implicit differentiation of the equilibrium.'
          $ref: '#/components/schemas/Series'
        static_force:
          description: 'F^M (N) = F_o^M (F̃_active + F̃_passive) at full activation (Eq. 4.36).'
          $ref: '#/components/schemas/Series'
        tendon_force:
          description: 'F^T (N) = F^M cos α (Eq. 4.26).'
          $ref: '#/components/schemas/Series'
        dynamic_force:
          description: 'F^dyn (N) = F̃^dyn(V^M/V^max) F^M with V^max = 10 L_o^M per second (Eqs. 3.5, 4.37); zero at or beyond V^max. The upper bound of `force`.'
          $ref: '#/components/schemas/Series'
        state:
          description: 'Fiber state per frame: `slack` (L^MT at most L_s^T plus the projected 0.4 L_o^M fiber: no force), `taut`, or `overstretched` (L^MT ≥ L_s^T + 1.6 L_o^M cos α0: passive force only).'
          type: array
          minItems: 1
          items:
            type: string
            enum: [slack, taut, overstretched]
        force:
          description: 'F (N): the muscle force of the static optimization, 0 ≤ F ≤ F^dyn.'
          $ref: '#/components/schemas/Series'
        activation:
          description: 'F/F^dyn (1); 0 where F^dyn = 0.'
          $ref: '#/components/schemas/Series'
    MuscleMapKeys:
      description: |
        Keyed by muscle id: exactly the 43 muscles (43 distinct keys, each a `MuscleId`), in the thesis'
        order; in two-leg responses 43 per side, suffixed (`glut_med1_r` ... `ext_hal_r`, then the `_l`
        ones).
      oneOf:
        - type: object
          minProperties: 43
          maxProperties: 43
          propertyNames:
            $ref: '#/components/schemas/MuscleId'
        - type: object
          minProperties: 43
          maxProperties: 86
          propertyNames:
            $ref: '#/components/schemas/SuffixedMuscleId'
    GeometryMuscles:
      description: The geometry quantities of each of the 43 muscles.
      allOf:
        - $ref: '#/components/schemas/MuscleMapKeys'
        - additionalProperties:
            allOf:
              - $ref: '#/components/schemas/MuscleQuantities'
              - propertyNames:
                  $ref: '#/components/schemas/GeometryQuantity'
    MuscleStateMuscles:
      description: The geometry and muscle-state quantities of each of the 43 muscles.
      allOf:
        - $ref: '#/components/schemas/MuscleMapKeys'
        - additionalProperties:
            allOf:
              - $ref: '#/components/schemas/MuscleQuantities'
              - propertyNames:
                  $ref: '#/components/schemas/MuscleStateQuantity'
    ForcesMuscles:
      description: The selected quantities of each of the 43 muscles.
      allOf:
        - $ref: '#/components/schemas/MuscleMapKeys'
        - additionalProperties:
            $ref: '#/components/schemas/MuscleQuantities'
    RequestWarning:
      description: |
        A warning about the request as a whole: `speeds_derived` (some speeds were derived, see
        `speeds_derived`), `options_ignored` (`options` given to /geometry or /muscle-state),
        `columns_ignored` (columns of OpenSim files beyond the model: pelvis, lumbar, arms, `*_force`, ...,
        listed in the message), `subject_segments_ignored` (ScaleSet segments the model does not have).
      type: object
      additionalProperties: false
      required: [code, message]
      properties:
        code:
          type: string
          enum: [speeds_derived, options_ignored, columns_ignored, subject_segments_ignored]
        message:
          type: string
    FramesWarning:
      description: |
        A warning about some frames of `/forces`: `infeasible_frames` (no forces within 0 ≤ F ≤ F^dyn meet
        the torques: forces achieve the nearest achievable torque and `frames.residuals` give the
        shortfall), `unsolved_frames` (status `iteration_limit` or `solver_failure`), `reserves_used` (more
        than 1e-3 N m of reserve torque).
      type: object
      additionalProperties: false
      required: [code, message, frames]
      properties:
        code:
          type: string
          enum: [infeasible_frames, unsolved_frames, reserves_used]
        message:
          type: string
        frames:
          $ref: '#/components/schemas/FrameIndices'
        side:
          description: 'The leg the frames are of, in two-leg responses.'
          $ref: '#/components/schemas/SideId'
    MuscleWarning:
      description: |
        A warning about one muscle over some frames (`/muscle-state` and `/forces`): `tendon_strain_high`
        (tendon strain ≥ 10 %), `fiber_velocity_above_max` (V^M ≥ V^max, dynamic force 0),
        `equilibrium_not_converged` (fiber-tendon equilibrium residual above 1e-9 F_o^M; values are the
        solver's last iterate), `overstretched` (passive force only; the thesis would report zero).
      type: object
      additionalProperties: false
      required: [code, message, muscle, frames]
      properties:
        code:
          type: string
          enum: [tendon_strain_high, fiber_velocity_above_max, equilibrium_not_converged, overstretched]
        message:
          type: string
        muscle:
          oneOf:
            - $ref: '#/components/schemas/MuscleId'
            - $ref: '#/components/schemas/SuffixedMuscleId'
        frames:
          $ref: '#/components/schemas/FrameIndices'
    Warning:
      description: A warning; `code` is machine-readable, `message` is prose.
      oneOf:
        - $ref: '#/components/schemas/RequestWarning'
        - $ref: '#/components/schemas/FramesWarning'
        - $ref: '#/components/schemas/MuscleWarning'
    FrameIndices:
      description: Zero-based indices of the frames concerned, increasing.
      type: array
      minItems: 1
      items:
        type: integer
        minimum: 0
    EmptyFrames:
      description: 'Per-frame results; only `/forces` has any, so this is an empty object (in two-leg responses an empty object per side).'
      oneOf:
        - type: object
          maxProperties: 0
        - type: object
          additionalProperties: false
          minProperties: 1
          properties:
            r:
              type: object
              maxProperties: 0
            l:
              type: object
              maxProperties: 0
    TorqueSeries:
      description: 'Series keyed by constrained coordinate (those the trial gives a torque for), N m; suffixed in two-leg responses.'
      type: object
      additionalProperties: false
      minProperties: 1
      patternProperties:
        '^(hip_flexion|hip_adduction|hip_rotation|knee_angle|ankle_angle|subtalar_angle)_(r|l)$':
          $ref: '#/components/schemas/Series'
      properties:
        hip_flexion:
          $ref: '#/components/schemas/Series'
        hip_adduction:
          $ref: '#/components/schemas/Series'
        hip_rotation:
          $ref: '#/components/schemas/Series'
        knee_angle:
          $ref: '#/components/schemas/Series'
        ankle_angle:
          $ref: '#/components/schemas/Series'
        subtalar_angle:
          $ref: '#/components/schemas/Series'
    ForcesFrames:
      description: The static optimization's per-frame results, each a series over frames.
      type: object
      additionalProperties: false
      required: [status, objective, iterations, max_activation, residuals]
      properties:
        status:
          description: |
            Outcome per frame: `optimal` (KKT conditions met, every torque matched); `infeasible` (no forces
            within bounds meet the torques: the forces achieve the achievable torque T* nearest to T and
            minimise the criterion subject to it); `iteration_limit` (the solver stopped before convergence;
            forces are its last iterate); `solver_failure` (the solver reported an error; forces are zero).
          type: array
          minItems: 1
          items:
            type: string
            enum: [optimal, infeasible, iteration_limit, solver_failure]
        objective:
          description: The criterion's value (1), including reserve terms.
          $ref: '#/components/schemas/Series'
        iterations:
          description: Solver iterations (1).
          type: array
          minItems: 1
          items:
            type: integer
            minimum: 0
        max_activation:
          description: max_i F_i/F^dyn_i (1).
          $ref: '#/components/schemas/Series'
        residuals:
          description: Achieved minus required torque (N m) per constrained coordinate (zero when optimal; T* − T when infeasible).
          $ref: '#/components/schemas/TorqueSeries'
        reserve_torques:
          description: Reserve actuator torques (N m) per constrained coordinate; present only with `options.reserves` enabled (and then `units` lists `frames.reserve_torques`).
          $ref: '#/components/schemas/TorqueSeries'
    SidedForcesFrames:
      description: 'Two-leg responses of `/forces`: the per-frame results of each side.'
      type: object
      additionalProperties: false
      minProperties: 1
      properties:
        r:
          $ref: '#/components/schemas/ForcesFrames'
        l:
          $ref: '#/components/schemas/ForcesFrames'
    GaitCyclePercent:
      description: 'Percent of the gait cycle of each frame, in [0, 100) (see `GaitEvents`).'
      type: array
      minItems: 1
      items:
        type: number
        minimum: 0
        exclusiveMaximum: 100
    Stance:
      description: 'Whether each frame lies in stance (from a cycle''s heel strike to its toe-off); present with toe-off events.'
      type: array
      minItems: 1
      items:
        type: boolean
    EmgCell:
      description: 'One (muscle, phase) cell of the EMG comparison, or `{"skipped": true}` for a phase without frames.'
      oneOf:
        - type: object
          additionalProperties: false
          required: [predicted, emg, agree]
          properties:
            predicted:
              description: 'The muscle''s mean force over the phase''s frames exceeds `threshold` times its peak over the trial.'
              type: boolean
            emg:
              description: 'Perry''s on-intervals cover at least half of the phase.'
              type: boolean
            agree:
              type: boolean
        - type: object
          additionalProperties: false
          required: [skipped]
          properties:
            skipped:
              const: true
    EmgTiming:
      description: |
        The predicted on/off timing against normative EMG timing (Perry 1992, `data/emg/` of the server):
        per muscle with EMG data (34 of the 43) and Perry phase, whether the force is on (its mean force over
        the frames whose `gait_cycle_percent` lies in the phase, ends included, exceeds `threshold` = 10 %
        of its peak over the trial), whether EMG is on (the on-intervals cover at least half of the phase),
        and whether they agree. The concordance index is the percentage of agreeing cells, per muscle and
        overall; phases with no frame are skipped.
      type: object
      additionalProperties: false
      required: [source, threshold, rule, phases, muscles, agree, cells, concordance_percent]
      properties:
        source:
          type: string
        threshold:
          type: number
        rule:
          type: string
        phases:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [id, name, start_percent, end_percent, frames]
            properties:
              id:
                type: string
              name:
                type: string
              start_percent:
                type: number
              end_percent:
                type: number
              frames:
                description: 'Frames whose gait-cycle percent lies in the phase.'
                type: integer
                minimum: 0
        muscles:
          type: object
          additionalProperties:
            type: object
            additionalProperties: false
            required: [on_intervals_percent, peak_force_N, phases, agree, cells, concordance_percent]
            properties:
              on_intervals_percent:
                type: array
                items:
                  type: array
                  minItems: 2
                  maxItems: 2
                  items:
                    type: number
              peak_force_N:
                type: number
              phases:
                type: object
                additionalProperties:
                  $ref: '#/components/schemas/EmgCell'
              agree:
                type: integer
              cells:
                type: integer
              concordance_percent:
                type: number
        agree:
          type: integer
        cells:
          type: integer
        concordance_percent:
          type: number
    Sha256:
      description: A SHA-256, in lower-case hexadecimal.
      type: string
      pattern: '^[0-9a-f]{64}$'
    Meta:
      description: |
        Where an answer comes from (docs/api.md "Provenance"): the API and server versions and the git
        commit of the build (one place: CMakeLists.txt's project version, `LEMMM_API_VERSION`, `git
        rev-parse HEAD` at configure time or `-DLEMMM_GIT_COMMIT`), the model's name with the SHA-256 of
        its file (two model files are told apart), the subject's factors' SHA-256, the sides computed and,
        for `/forces`, the options in effect after defaults. The same for every answer of one server to
        the same request.
      type: object
      additionalProperties: false
      required: [api_version, server_version, model, sides]
      properties:
        api_version:
          description: The API's major version, the `1` of the `/v1/` paths.
          type: string
          const: '1'
        server_version:
          description: The server's version, as `X-Lemmm-Version` and `lemmm-server --version` say.
          type: string
          pattern: '^[0-9]+\.[0-9]+\.[0-9]+([-+][0-9A-Za-z.+-]*)?$'
        git_commit:
          description: The commit the server was built from; absent when the build did not know it.
          type: string
          pattern: '^[0-9A-Za-z._+-]{1,64}$'
        model:
          type: object
          additionalProperties: false
          required: [name, sha256]
          properties:
            name:
              description: The model's name (`GET /model`).
              type: string
            sha256:
              description: SHA-256 of the model file's bytes, as the server read them at start.
              $ref: '#/components/schemas/Sha256'
        subject:
          description: With a subject only. The model used is the server's model scaled by these factors.
          type: object
          additionalProperties: false
          required: [form, sha256]
          properties:
            form:
              description: How the subject was given.
              type: string
              enum: [scale_set, scale_factors, height_m]
            sha256:
              description: SHA-256 of the subject's effective factors (both sides, and the strength factor) as the server keys them.
              $ref: '#/components/schemas/Sha256'
        sides:
          description: The legs computed (`r` for an unsuffixed request).
          type: array
          minItems: 1
          maxItems: 2
          uniqueItems: true
          items:
            $ref: '#/components/schemas/SideId'
        options:
          description: '`/forces` only: the static optimization as run, defaults filled in.'
          type: object
          additionalProperties: false
          required: [criterion, solver, reserves]
          properties:
            criterion:
              type: string
              enum: [activation, stress, minmax]
            exponent:
              description: The criterion's p (absent for `minmax`, which has none).
              type: number
              minimum: 1
              maximum: 10
            solver:
              type: string
              enum: [dual_newton, ipopt]
            reserves:
              type: object
              additionalProperties: false
              required: [enabled, optimal_torque_Nm]
              properties:
                enabled:
                  type: boolean
                optimal_torque_Nm:
                  type: number
                  exclusiveMinimum: 0
    ComputeResponse:
      description: The parts every compute response has.
      type: object
      additionalProperties: false
      required: [endpoint, model, meta, time, units, coordinates, speeds, muscles, frames, warnings]
      properties:
        endpoint:
          description: The path that computed the response (without `/v1`, whichever path was asked).
          type: string
          enum: [/geometry, /muscle-state, /forces]
        model:
          $ref: '#/components/schemas/ResponseModel'
        meta:
          $ref: '#/components/schemas/Meta'
        sides:
          description: 'Two-leg requests (suffixed names) only, the sides computed, right first.'
          type: array
          minItems: 1
          maxItems: 2
          uniqueItems: true
          items:
            $ref: '#/components/schemas/SideId'
        time:
          description: The trial's times (s).
          $ref: '#/components/schemas/Series'
        gait_cycle_percent:
          description: 'With events, per frame (two legs, by side).'
          oneOf:
            - $ref: '#/components/schemas/GaitCyclePercent'
            - type: object
              additionalProperties: false
              properties:
                r:
                  $ref: '#/components/schemas/GaitCyclePercent'
                l:
                  $ref: '#/components/schemas/GaitCyclePercent'
        stance:
          description: 'With toe-off events, per frame (two legs, by side).'
          oneOf:
            - $ref: '#/components/schemas/Stance'
            - type: object
              additionalProperties: false
              properties:
                r:
                  $ref: '#/components/schemas/Stance'
                l:
                  $ref: '#/components/schemas/Stance'
        emg_timing:
          description: '`/forces` with events: the EMG timing comparison (two legs, by side).'
          oneOf:
            - $ref: '#/components/schemas/EmgTiming'
            - type: object
              additionalProperties: false
              properties:
                r:
                  $ref: '#/components/schemas/EmgTiming'
                l:
                  $ref: '#/components/schemas/EmgTiming'
        units:
          $ref: '#/components/schemas/ResponseUnits'
        coordinates:
          oneOf:
            - $ref: '#/components/schemas/JointCoordinates'
            - $ref: '#/components/schemas/SidedJointCoordinates'
        speeds:
          oneOf:
            - $ref: '#/components/schemas/JointSpeeds'
            - $ref: '#/components/schemas/SidedJointCoordinates'
        speeds_derived:
          $ref: '#/components/schemas/SpeedsDerived'
        muscles:
          description: Per-muscle quantities keyed by muscle id, all 43 in the thesis' order.
          type: object
        frames:
          description: Per-frame results of the static optimization (empty except for `/forces`).
          type: object
        warnings:
          description: "Everything the caller should know about the result, in this order: `speeds_derived`; the per-muscle warnings, in muscle order; the per-frame warnings of /forces; `options_ignored`."
          type: array
          items:
            $ref: '#/components/schemas/Warning'
    GeometryResponse:
      allOf:
        - $ref: '#/components/schemas/ComputeResponse'
        - properties:
            endpoint:
              const: /geometry
            meta:
              not:
                required: [options]
            units:
              propertyNames:
                not:
                  pattern: '^frames\.'
            muscles:
              $ref: '#/components/schemas/GeometryMuscles'
            frames:
              $ref: '#/components/schemas/EmptyFrames'
            warnings:
              items:
                $ref: '#/components/schemas/RequestWarning'
    MuscleStateResponse:
      allOf:
        - $ref: '#/components/schemas/ComputeResponse'
        - properties:
            endpoint:
              const: /muscle-state
            meta:
              not:
                required: [options]
            units:
              propertyNames:
                not:
                  pattern: '^frames\.'
            muscles:
              $ref: '#/components/schemas/MuscleStateMuscles'
            frames:
              $ref: '#/components/schemas/EmptyFrames'
            warnings:
              items:
                not:
                  $ref: '#/components/schemas/FramesWarning'
    ForcesResponse:
      allOf:
        - $ref: '#/components/schemas/ComputeResponse'
        - properties:
            endpoint:
              const: /forces
            meta:
              required: [options]
            units:
              required: [frames.objective, frames.max_activation, frames.residuals]
              properties:
                frames.objective:
                  const: '1'
                frames.max_activation:
                  const: '1'
                frames.residuals:
                  const: N m
                frames.reserve_torques:
                  const: N m
            muscles:
              $ref: '#/components/schemas/ForcesMuscles'
            frames:
              oneOf:
                - $ref: '#/components/schemas/ForcesFrames'
                - $ref: '#/components/schemas/SidedForcesFrames'
            warnings:
              items:
                not:
                  properties:
                    code:
                      const: options_ignored
          # units lists frames.reserve_torques exactly when frames has it (reserves enabled).
          if:
            required: [frames]
            properties:
              frames:
                anyOf:
                  - required: [reserve_torques]
                    properties:
                      reserve_torques:
                        $ref: '#/components/schemas/TorqueSeries'
                  - required: [r]
                    properties:
                      r:
                        required: [reserve_torques]
                        properties:
                          reserve_torques:
                            $ref: '#/components/schemas/TorqueSeries'
                  - required: [l]
                    properties:
                      l:
                        required: [reserve_torques]
                        properties:
                          reserve_torques:
                            $ref: '#/components/schemas/TorqueSeries'
          then:
            properties:
              units:
                required: [frames.reserve_torques]
                properties:
                  frames.reserve_torques:
                    const: N m
          else:
            properties:
              units:
                not:
                  required: [frames.reserve_torques]
                  properties:
                    frames.reserve_torques:
                      const: N m

    # ------------------------------------------------------------------ service
    Health:
      description: Liveness of the server and what it serves.
      type: object
      additionalProperties: false
      required: [status, model, muscles, threads]
      properties:
        status:
          description: '`ok` while the server serves, `draining` once it stops after SIGTERM.'
          type: string
          enum: [ok, draining]
        model:
          description: The loaded model's name.
          type: string
        muscles:
          description: Number of muscles of the model (1).
          type: integer
          const: 43
        threads:
          description: Worker threads computing frames (`--threads`; 1).
          type: integer
          minimum: 1
    Live:
      description: The answer of `GET /livez`.
      type: object
      additionalProperties: false
      required: [status]
      properties:
        status:
          const: alive
    Ready:
      description: The answer of `GET /readyz`.
      type: object
      additionalProperties: false
      required: [status, queue_depth, queue_threshold]
      properties:
        status:
          description: '`ready` (200), `draining` (after SIGTERM) or `busy` (more work queued than the threshold).'
          type: string
          enum: [ready, draining, busy]
        queue_depth:
          description: Frame chunks waiting for a worker now.
          type: integer
          minimum: 0
        queue_threshold:
          description: The threshold (`--ready-queue-threshold`).
          type: integer
          minimum: 1
    ReadyOk:
      allOf:
        - $ref: '#/components/schemas/Ready'
        - properties:
            status:
              const: ready
    ReadyNot:
      allOf:
        - $ref: '#/components/schemas/Ready'
        - properties:
            status:
              enum: [draining, busy]
    HealthOk:
      description: The answer of `GET /healthz` while the server serves (200).
      allOf:
        - $ref: '#/components/schemas/Health'
        - properties:
            status:
              const: ok
    HealthDraining:
      description: The answer of `GET /healthz` while the server drains (503).
      allOf:
        - $ref: '#/components/schemas/Health'
        - properties:
            status:
              const: draining
    ModelCoordinate:
      type: object
      additionalProperties: false
      required: [id, range_rad]
      properties:
        id:
          $ref: '#/components/schemas/CoordinateId'
        range_rad:
          description: '[min, max] (rad, joint convention): a trial coordinate outside it is a 422.'
          type: array
          minItems: 2
          maxItems: 2
          items:
            type: number
    ModelMuscle:
      type: object
      additionalProperties: false
      required: [number, id, name, max_isometric_force_N, optimal_fiber_length_m, pennation_angle_rad,
                 tendon_slack_length_m, coordinates, path_points]
      properties:
        number:
          description: The thesis' muscle number, 1-43.
          type: integer
          minimum: 1
          maximum: 43
        id:
          $ref: '#/components/schemas/MuscleId'
        name:
          description: Anatomical name.
          type: string
        max_isometric_force_N:
          description: F_o^M (N).
          type: number
          exclusiveMinimum: 0
        optimal_fiber_length_m:
          description: L_o^M (m).
          type: number
          exclusiveMinimum: 0
        pennation_angle_rad:
          description: α0, the pennation angle at optimal fiber length (rad).
          type: number
          minimum: 0
        tendon_slack_length_m:
          description: L_s^T (m).
          type: number
          exclusiveMinimum: 0
        coordinates:
          description: The coordinates the muscle crosses (the keys of its `moment_arms`), in coordinate order.
          type: array
          minItems: 1
          uniqueItems: true
          items:
            $ref: '#/components/schemas/CoordinateId'
        path_points:
          description: Number of path points (1), including conditional wrapping points.
          type: integer
          minimum: 2
    ModelDescription:
      type: object
      additionalProperties: false
      required: [name, description, coordinates, torque_coordinates, muscles]
      properties:
        name:
          type: string
        description:
          description: Provenance of the model's numbers (prose).
          type: string
        coordinates:
          description: The seven coordinates, in coordinate order, with their ranges.
          type: array
          minItems: 7
          maxItems: 7
          items:
            $ref: '#/components/schemas/ModelCoordinate'
        torque_coordinates:
          description: The coordinates whose torques `/forces` can constrain.
          type: array
          minItems: 6
          maxItems: 6
          uniqueItems: true
          items:
            $ref: '#/components/schemas/TorqueCoordinateId'
        muscles:
          description: The 43 muscles in the thesis' order.
          type: array
          minItems: 43
          maxItems: 43
          items:
            $ref: '#/components/schemas/ModelMuscle'
        subject:
          description: 'POST /model only: the subject the model was scaled to, with the factors of the side described.'
          type: object
          additionalProperties: false
          required: [form, side, factors, max_isometric_force_factor, strength, ignored_segments]
          properties:
            form:
              type: string
              enum: [scale_set, scale_factors, height_m]
            side:
              $ref: '#/components/schemas/SideId'
            factors:
              description: Per body (pelvis, femur, tibia, patella, talus, calcaneus, toes), [sx, sy, sz].
              type: object
              additionalProperties:
                type: array
                minItems: 3
                maxItems: 3
                items:
                  type: number
            max_isometric_force_factor:
              type: number
            mass_kg:
              type: number
            height_m:
              type: number
            strength:
              type: string
              enum: [none, mass]
            ignored_segments:
              type: array
              items:
                type: string

    # ------------------------------------------------------------------ errors
    # BEGIN problem catalogue: generated from service/src/problems.cpp by tests/unit/service/problems_test.cpp (LEMMM_UPDATE_CATALOGUE=1); do not edit
    ProblemType:
      description: |
        The `type` of a problem document: one URI per kind of problem (RFC 9457 section 3.1.1; a `tag:` URI,
        RFC 4151, names it and is not meant to be fetched). `about:blank` only for a status outside this
        table, which is never expected. Request bodies may have the Content-Encoding `identity`, `gzip`, `deflate`, `br`.

        | type | status | title | when |
        |---|---|---|---|
        | `tag:lemmm.invalid,2026:problem:bad-request` | 400 | Bad request | the request is not valid HTTP/1.1 (an unknown method token, a malformed request line or header, a header line over 8192 bytes), its framing is ambiguous (two Content-Length headers, Content-Length with Transfer-Encoding, a Transfer-Encoding other than chunked, a NUL byte in a header: the connection is closed), or its body cannot be read (broken chunked or multipart framing, a Content-Encoding the body does not have) |
        | `tag:lemmm.invalid,2026:problem:malformed-json` | 400 | Malformed JSON | the body (or the options part) is not JSON: one error (code syntax) where parsing broke |
        | `tag:lemmm.invalid,2026:problem:json-too-deep` | 400 | JSON nested too deeply | arrays and objects nest more than 32 levels deep: one error (code too_deep) where level 33 opens |
        | `tag:lemmm.invalid,2026:problem:unauthorized` | 401 | Unauthorized | the server has a token and the request has no Authorization: Bearer header, or another token (every route but the probes and the web app's files) |
        | `tag:lemmm.invalid,2026:problem:origin-not-allowed` | 403 | Origin not allowed | a CORS preflight from an origin that --cors-origins does not allow |
        | `tag:lemmm.invalid,2026:problem:not-found` | 404 | Not found | no resource at the path |
        | `tag:lemmm.invalid,2026:problem:method-not-allowed` | 405 | Method not allowed | a known path with a method it does not take (Allow lists the ones it does) |
        | `tag:lemmm.invalid,2026:problem:not-acceptable` | 406 | Not acceptable | the Accept header of a compute request allows none of application/json, text/csv and text/x-opensim-storage |
        | `tag:lemmm.invalid,2026:problem:request-timeout` | 408 | Request timeout | the body did not arrive within --request-timeout-s, or stalled longer than --read-timeout-s between two reads; the connection is closed |
        | `tag:lemmm.invalid,2026:problem:length-required` | 411 | Length required | a POST, PUT or PATCH with neither Content-Length nor Transfer-Encoding, on any path |
        | `tag:lemmm.invalid,2026:problem:payload-too-large` | 413 | Payload too large | the body (its Content-Length, or the bytes of a chunked or compressed body as they arrive) exceeds --max-body-bytes; the connection is closed after a lingering close, so that a client still sending reads the answer |
        | `tag:lemmm.invalid,2026:problem:too-many-frames` | 413 | Too many frames | the trial has more frames than --max-frames: one error (code too_many_frames) at /time or the file part |
        | `tag:lemmm.invalid,2026:problem:too-many-values` | 413 | Too many values | the body holds more JSON values than a trial of --max-frames frames can (21 per frame, plus 4096): one error (code too_many_values) at "" |
        | `tag:lemmm.invalid,2026:problem:too-many-parts` | 413 | Too many parts | a multipart request of more than 8 parts |
        | `tag:lemmm.invalid,2026:problem:uri-too-long` | 414 | URI too long | the request line is longer than 8192 bytes |
        | `tag:lemmm.invalid,2026:problem:unsupported-media-type` | 415 | Unsupported media type | the body's Content-Type is not application/json (or, on a compute path, multipart/form-data with a boundary), or its Content-Encoding is not one of identity, gzip, deflate and br |
        | `tag:lemmm.invalid,2026:problem:invalid-trial` | 422 | The trial is not valid | well-formed JSON (or files) that is not a valid request for the endpoint: errors lists every problem (at most 50; detail gives the total), each with its pointer and code |
        | `tag:lemmm.invalid,2026:problem:internal-error` | 500 | Internal server error | an unexpected internal error |
        | `tag:lemmm.invalid,2026:problem:server-busy` | 503 | Server busy | the worker queue (or the Ipopt lane's) is full, or the bodies being received exceed --max-inflight-body-bytes (Retry-After: 1) |
        | `tag:lemmm.invalid,2026:problem:time-limit-exceeded` | 503 | Request time limit exceeded | computing did not finish within --request-timeout-s (Retry-After: 5); nothing is returned |
      type: string
      enum:
        - 'tag:lemmm.invalid,2026:problem:bad-request'
        - 'tag:lemmm.invalid,2026:problem:malformed-json'
        - 'tag:lemmm.invalid,2026:problem:json-too-deep'
        - 'tag:lemmm.invalid,2026:problem:unauthorized'
        - 'tag:lemmm.invalid,2026:problem:origin-not-allowed'
        - 'tag:lemmm.invalid,2026:problem:not-found'
        - 'tag:lemmm.invalid,2026:problem:method-not-allowed'
        - 'tag:lemmm.invalid,2026:problem:not-acceptable'
        - 'tag:lemmm.invalid,2026:problem:request-timeout'
        - 'tag:lemmm.invalid,2026:problem:length-required'
        - 'tag:lemmm.invalid,2026:problem:payload-too-large'
        - 'tag:lemmm.invalid,2026:problem:too-many-frames'
        - 'tag:lemmm.invalid,2026:problem:too-many-values'
        - 'tag:lemmm.invalid,2026:problem:too-many-parts'
        - 'tag:lemmm.invalid,2026:problem:uri-too-long'
        - 'tag:lemmm.invalid,2026:problem:unsupported-media-type'
        - 'tag:lemmm.invalid,2026:problem:invalid-trial'
        - 'tag:lemmm.invalid,2026:problem:internal-error'
        - 'tag:lemmm.invalid,2026:problem:server-busy'
        - 'tag:lemmm.invalid,2026:problem:time-limit-exceeded'
        - about:blank
      x-catalogue:
        - {type: 'tag:lemmm.invalid,2026:problem:bad-request', status: 400, title: 'Bad request'}
        - {type: 'tag:lemmm.invalid,2026:problem:malformed-json', status: 400, title: 'Malformed JSON'}
        - {type: 'tag:lemmm.invalid,2026:problem:json-too-deep', status: 400, title: 'JSON nested too deeply'}
        - {type: 'tag:lemmm.invalid,2026:problem:unauthorized', status: 401, title: 'Unauthorized'}
        - {type: 'tag:lemmm.invalid,2026:problem:origin-not-allowed', status: 403, title: 'Origin not allowed'}
        - {type: 'tag:lemmm.invalid,2026:problem:not-found', status: 404, title: 'Not found'}
        - {type: 'tag:lemmm.invalid,2026:problem:method-not-allowed', status: 405, title: 'Method not allowed'}
        - {type: 'tag:lemmm.invalid,2026:problem:not-acceptable', status: 406, title: 'Not acceptable'}
        - {type: 'tag:lemmm.invalid,2026:problem:request-timeout', status: 408, title: 'Request timeout'}
        - {type: 'tag:lemmm.invalid,2026:problem:length-required', status: 411, title: 'Length required'}
        - {type: 'tag:lemmm.invalid,2026:problem:payload-too-large', status: 413, title: 'Payload too large'}
        - {type: 'tag:lemmm.invalid,2026:problem:too-many-frames', status: 413, title: 'Too many frames'}
        - {type: 'tag:lemmm.invalid,2026:problem:too-many-values', status: 413, title: 'Too many values'}
        - {type: 'tag:lemmm.invalid,2026:problem:too-many-parts', status: 413, title: 'Too many parts'}
        - {type: 'tag:lemmm.invalid,2026:problem:uri-too-long', status: 414, title: 'URI too long'}
        - {type: 'tag:lemmm.invalid,2026:problem:unsupported-media-type', status: 415, title: 'Unsupported media type'}
        - {type: 'tag:lemmm.invalid,2026:problem:invalid-trial', status: 422, title: 'The trial is not valid'}
        - {type: 'tag:lemmm.invalid,2026:problem:internal-error', status: 500, title: 'Internal server error'}
        - {type: 'tag:lemmm.invalid,2026:problem:server-busy', status: 503, title: 'Server busy'}
        - {type: 'tag:lemmm.invalid,2026:problem:time-limit-exceeded', status: 503, title: 'Request time limit exceeded'}
    ProblemItemCode:
      description: |
        What is wrong at an item's pointer, for programs (the message is for people):

        | code | meaning |
        |---|---|
        | `missing` | a required member, part or value is absent (time, torques for /forces, a speed of a single frame) |
        | `empty` | an array or object that must not be empty is (time, torques) |
        | `unknown_key` | a member that this object does not take (a misspelt coordinate, an unknown option) |
        | `wrong_type` | a value of the wrong JSON type (an object for an array, a string for an object, ...) |
        | `not_a_number` | a series value that is not a number (a string, null, a boolean, an array) |
        | `overflow` | a number beyond the range of double precision, such as 1e400 |
        | `length_mismatch` | a series whose length differs from time's |
        | `not_increasing` | times, heel strikes or toe-offs that do not strictly increase |
        | `out_of_range` | a number outside its allowed range: a coordinate outside the model's range, a speed, torque or time beyond the plausibility limits, a time step below 1e-6 s, an option or scale factor outside its bounds |
        | `invalid_value` | a value that is not one of those allowed (units.angle, foot_angles, a quantity name, a query parameter) |
        | `duplicate_key` | a key repeated in one object (which value was meant is ambiguous) |
        | `not_computed` | an output that the endpoint does not compute (fiber_length from /geometry) |
        | `conflict` | values that cannot go together: suffixed and unsuffixed names, a speed without its coordinate, events of a leg the request does not have, an exponent with minmax, the thesis' file with OpenSim files |
        | `solver_not_allowed` | a solver that this server refuses (--solvers) |
        | `unknown_part` | a multipart part that the endpoints do not take |
        | `duplicate_part` | a multipart part given twice |
        | `file_format` | a file part that does not read (part, line and column say where) |
        | `syntax` | where the JSON text breaks (400 Malformed JSON) |
        | `too_deep` | where nesting passes 32 levels (400 JSON nested too deeply) |
        | `too_many_values` | the body holds more JSON values than the frame limit allows (413) |
        | `too_many_frames` | the trial has more frames than --max-frames (413) |
      type: string
      enum:
        - missing
        - empty
        - unknown_key
        - wrong_type
        - not_a_number
        - overflow
        - length_mismatch
        - not_increasing
        - out_of_range
        - invalid_value
        - duplicate_key
        - not_computed
        - conflict
        - solver_not_allowed
        - unknown_part
        - duplicate_part
        - file_format
        - syntax
        - too_deep
        - too_many_values
        - too_many_frames
    # END problem catalogue
    ProblemItem:
      type: object
      additionalProperties: false
      required: [pointer, code, message]
      properties:
        pointer:
          description: JSON pointer (RFC 6901) into the request body; `""` is the whole body. For a file part of a multipart request, `/<part>` (`/kinetics`), with `part`, `line` and `column`.
          type: string
          format: json-pointer
        code:
          $ref: '#/components/schemas/ProblemItemCode'
        message:
          description: What is wrong, for people (its wording may change; `code` does not).
          type: string
        part:
          description: The multipart part (the file) the problem is in.
          type: string
        line:
          description: The 1-based line of the part.
          type: integer
          minimum: 1
        column:
          description: The 1-based column (field) of the line.
          type: integer
          minimum: 1
    Problem:
      description: RFC 9457 problem details with the list of offending fields.
      type: object
      additionalProperties: false
      required: [type, title, status, errors]
      properties:
        type:
          $ref: '#/components/schemas/ProblemType'
        title:
          description: Short summary of the problem type (one per type, `ProblemType`).
          type: string
        status:
          description: The HTTP status code.
          type: integer
        detail:
          description: Explanation of this occurrence.
          type: string
        instance:
          description: This occurrence's request id, the `X-Request-Id` of the answer (and of the server's log line). Every answer of the server has it (the `ProblemNNN` schemas require it).
          type: string
          pattern: '^[A-Za-z0-9._:-]{1,128}$'
        errors:
          description: The offending parts of the request body (empty when the problem is not about its content).
          type: array
          items:
            $ref: '#/components/schemas/ProblemItem'
    Problem400:
      description: |
        `Malformed JSON` (one error: where parsing broke), `JSON nested too deeply` (one error: where the
        33rd level opens) or `Bad request` (the HTTP request itself; no error, no body pointer).
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [instance]
          properties:
            status:
              const: 400
            title:
              enum: [Malformed JSON, JSON nested too deeply, Bad request]
            type:
              enum: ['tag:lemmm.invalid,2026:problem:malformed-json', 'tag:lemmm.invalid,2026:problem:json-too-deep', 'tag:lemmm.invalid,2026:problem:bad-request']
            errors:
              maxItems: 1
    Problem401:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 401
            title:
              const: Unauthorized
            type:
              const: 'tag:lemmm.invalid,2026:problem:unauthorized'
            errors:
              maxItems: 0
    Problem403:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 403
            title:
              const: Origin not allowed
            type:
              const: 'tag:lemmm.invalid,2026:problem:origin-not-allowed'
            errors:
              maxItems: 0
    Problem404:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 404
            title:
              const: Not found
            type:
              const: 'tag:lemmm.invalid,2026:problem:not-found'
            errors:
              maxItems: 0
    Problem405:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 405
            title:
              const: Method not allowed
            type:
              const: 'tag:lemmm.invalid,2026:problem:method-not-allowed'
            errors:
              maxItems: 0
    Problem406:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 406
            title:
              const: Not acceptable
            type:
              const: 'tag:lemmm.invalid,2026:problem:not-acceptable'
            errors:
              maxItems: 0
    Problem408:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 408
            title:
              const: Request timeout
            type:
              const: 'tag:lemmm.invalid,2026:problem:request-timeout'
            errors:
              maxItems: 0
    Problem411:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 411
            title:
              const: Length required
            type:
              const: 'tag:lemmm.invalid,2026:problem:length-required'
            errors:
              maxItems: 0
    Problem413:
      description: |
        `Payload too large` or `Too many parts` (no error), `Too many values` (one error, at `""`) or
        `Too many frames` (one error, at `/time`, or the file part that has too many rows).
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 413
            title:
              enum: [Payload too large, Too many parts, Too many values, Too many frames]
            type:
              enum: ['tag:lemmm.invalid,2026:problem:payload-too-large', 'tag:lemmm.invalid,2026:problem:too-many-parts', 'tag:lemmm.invalid,2026:problem:too-many-values', 'tag:lemmm.invalid,2026:problem:too-many-frames']
          if:
            required: [title]
            properties:
              title:
                enum: [Payload too large, Too many parts]
          then:
            properties:
              errors:
                maxItems: 0
          else:
            properties:
              errors:
                minItems: 1
                maxItems: 1
            if:
              required: [title]
              properties:
                title:
                  const: Too many frames
            then:
              properties:
                errors:
                  items:
                    properties:
                      pointer:
                        enum: [/time, /kinematics, /thesis]
            else:
              properties:
                errors:
                  items:
                    properties:
                      pointer:
                        const: ''
    Problem414:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 414
            title:
              const: URI too long
            type:
              const: 'tag:lemmm.invalid,2026:problem:uri-too-long'
            errors:
              maxItems: 0
    Problem415:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 415
            title:
              const: Unsupported media type
            type:
              const: 'tag:lemmm.invalid,2026:problem:unsupported-media-type'
            errors:
              maxItems: 0
    Problem422:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 422
            title:
              const: The trial is not valid
            type:
              const: 'tag:lemmm.invalid,2026:problem:invalid-trial'
            errors:
              minItems: 1
              maxItems: 50
    Problem500:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [instance]
          properties:
            status:
              const: 500
            title:
              const: Internal server error
            type:
              const: 'tag:lemmm.invalid,2026:problem:internal-error'
            errors:
              maxItems: 0
    Problem503:
      description: '`Server busy` (the worker queue is full) or `Request time limit exceeded` (computing took too long).'
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail, instance]
          properties:
            status:
              const: 503
            title:
              enum: [Server busy, Request time limit exceeded]
            type:
              enum: ['tag:lemmm.invalid,2026:problem:server-busy', 'tag:lemmm.invalid,2026:problem:time-limit-exceeded']
            errors:
              maxItems: 0

  securitySchemes:
    bearerAuth:
      type: http
      scheme: bearer
      description: |
        Applies only when the server was started with a token (`LEMMM_AUTH_TOKEN`, or `--auth-token-file`
        / `LEMMM_AUTH_TOKEN_FILE` naming a file that holds it; trailing whitespace is ignored). Send
        `Authorization: Bearer <token>` on every request except the probes (`GET /livez`, `/readyz`, `/healthz`), the web app's files and CORS preflights. The
        token is opaque to clients and compared in constant time. A server started without a token
        requires nothing.

  headers:
    ETag:
      description: A strong entity tag of the web app's file, `"` + the first 32 hex digits of its SHA-256 + `"`.
      required: true
      schema:
        type: string
        pattern: '^"[0-9a-f]{32}"$'
    Cache-Control:
      description: '`no-cache`: a cache may keep the file but must revalidate it (`If-None-Match`) before using it.'
      required: true
      schema:
        type: string
        const: no-cache
    Content-Security-Policy:
      description: |
        Allows nothing from another origin: `default-src 'none'; script-src 'self'; style-src 'self'; img-src
        'self' data: blob:; connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'`.
      required: true
      schema:
        type: string
        pattern: "^default-src 'none'; "
    X-Content-Type-Options:
      description: '`nosniff`: browsers use the `Content-Type` as sent.'
      required: true
      schema:
        type: string
        const: nosniff
    X-Request-Id:
      description: |
        The request's id: the client's own `X-Request-Id` when it matches `^[A-Za-z0-9._:-]{1,128}$`,
        otherwise a random UUID (version 4) made by the server. Also in the server's log line of the
        request.
      required: true
      schema:
        type: string
        pattern: '^[A-Za-z0-9._:-]{1,128}$'
    X-Lemmm-Version:
      description: |
        The server's version (`lemmm-server --version`; CMakeLists.txt's project version, one place in the
        build), on every answer, whoever made it. Its API version, git commit and model are in the `meta` of
        compute answers and in `lemmm_build_info` of `GET /metrics`.
      required: true
      schema:
        type: string
        pattern: '^[0-9]+\.[0-9]+\.[0-9]+([-+][0-9A-Za-z.+-]*)?$'
    X-Lemmm-Meta:
      description: |
        The `meta` of a table answer (CSV or Storage), which has no place for it in a CSV file: one line of
        JSON with only ASCII characters (schema `Meta`). A Storage file also carries it as `lemmm_*`
        header lines. Sent with table answers only (a JSON answer has `meta` in its body).
      required: false
      schema:
        type: string
        contentMediaType: application/json
    Retry-After:
      description: 'Seconds to wait before retrying (s): 1 when the queue was full, 5 after the request time limit.'
      required: true
      schema:
        type: integer
        minimum: 1
    WWW-Authenticate:
      description: '`Bearer realm="lemmm"`, with `, error="invalid_token"` when a token was sent but is not the right one.'
      required: true
      schema:
        type: string
        enum: ['Bearer realm="lemmm"', 'Bearer realm="lemmm", error="invalid_token"']
    Allow:
      description: The methods the path supports.
      required: true
      schema:
        type: string
        enum: ['POST, OPTIONS', 'GET, HEAD, OPTIONS', 'GET, HEAD, POST, OPTIONS']
    Connection-Close:
      description: '`close`: the server closes the connection after this answer (the request was not read completely).'
      required: true
      schema:
        type: string
        pattern: '(^|,) *close *(,|$)'
    Content-Encoding:
      description: '`gzip` or `br` when the request''s `Accept-Encoding` allowed it (the body is compressed; `Content-Length`, if any, counts compressed bytes).'
      schema:
        type: string
        enum: [gzip, br]
    Access-Control-Allow-Origin:
      description: 'Only for a request whose `Origin` is allowed (`--cors-origins`): that origin, or `*` when every origin is.'
      schema:
        type: string
        minLength: 1
    Access-Control-Expose-Headers:
      description: 'Only with `Access-Control-Allow-Origin`: the response headers a browser script may read.'
      schema:
        type: string
        const: X-Request-Id, Retry-After
    Vary:
      description: |
        On every response: `Accept-Encoding` (responses may be compressed), and `Origin, Accept-Encoding`
        when the server has a list of CORS origins (not `*`), since `Access-Control-Allow-Origin` then
        names the request's origin.
      schema:
        type: string
        enum: [Accept-Encoding, 'Origin, Accept-Encoding']
    Access-Control-Allow-Methods:
      description: Preflights only.
      schema:
        type: string
        const: GET, POST, OPTIONS
    Access-Control-Allow-Headers:
      description: Preflights only.
      schema:
        type: string
        const: Authorization, Content-Type, X-Request-Id
    Access-Control-Max-Age:
      description: Preflights only; how long (s) a browser may cache the preflight's answer.
      schema:
        type: integer
        const: 600
    Allow-Optional:
      description: '`OPTIONS` without preflight headers only: the methods the path supports.'
      schema:
        type: string
        enum: ['POST, OPTIONS', 'GET, HEAD, OPTIONS', 'GET, HEAD, POST, OPTIONS']

  responses:
    MalformedJson:
      description: |
        The body is not valid JSON (title `Malformed JSON`): one error, whose `pointer` is the JSON pointer
        of the value being read where parsing broke (`message` and `detail` give the parser's message, with
        line and column). Within an array that is the element being read (`{"time": [0.0, ` → `/time/1`;
        `NaN` as the second value of `coordinates.knee_angle` → `/coordinates/knee_angle/1`), within an
        object the member whose key was read last; `""` when the body is not JSON at all (`not json`, an
        empty body) or has something after a complete JSON value. `NaN`, `Infinity`, `-Infinity`, bytes
        that are not UTF-8 (in a string or a key), unescaped control characters and comments are all
        malformed JSON.

        Title `JSON nested too deeply`: arrays and objects nest more than 32 levels deep (the top-level
        value is level 1); one error, at the value that opens level 33 (`[` repeated 100000 times →
        `/0/0/.../0` with 32 tokens). Refused before anything else is done with the body.

        Title `Bad request` (no errors): the HTTP request itself is not valid HTTP/1.1 (an unknown method
        token, a malformed request line, a header line over 8192 bytes).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem400'
          examples:
            truncated_body:
              $ref: '#/components/examples/MalformedJsonProblem'
            nested_too_deeply:
              $ref: '#/components/examples/NestedTooDeeplyProblem'
    BadRequest:
      description: |
        Answered outside the operations, to any request that is not valid HTTP/1.1: an unknown or
        lower-case method token (`FOO / HTTP/1.1`), a request line without a version or with another one,
        a NUL byte in the request line, a header line over 8192 bytes, bytes that are no request at all.
        Title `Bad request`, no errors.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem400'
          example:
            type: 'tag:lemmm.invalid,2026:problem:bad-request'
            title: Bad request
            status: 400
            detail: the request is not valid HTTP/1.1
            instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
            errors: []
    Unauthorized:
      description: |
        The server requires a bearer token (see the security scheme `bearerAuth`) and the request has none
        (`WWW-Authenticate: Bearer realm="lemmm"`) or a wrong one (`..., error="invalid_token"`). Nothing
        was computed; a compute request's body is read and discarded.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        WWW-Authenticate:
          $ref: '#/components/headers/WWW-Authenticate'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem401'
          examples:
            no_token:
              summary: No Authorization header
              value:
                type: 'tag:lemmm.invalid,2026:problem:unauthorized'
                title: Unauthorized
                status: 401
                detail: 'this server requires "Authorization: Bearer <token>" on every route but the probes and the web app'
                instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
                errors: []
            wrong_token:
              summary: A token that is not the server's
              value:
                type: 'tag:lemmm.invalid,2026:problem:unauthorized'
                title: Unauthorized
                status: 401
                detail: the bearer token is not valid for this server
                instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
                errors: []
    PreflightForbidden:
      description: |
        Answered outside the operations: a CORS preflight (`OPTIONS` with `Origin` and
        `Access-Control-Request-Method`, on any path) from an origin that `--cors-origins` does not allow
        (every origin, when the server has no `--cors-origins`). No CORS header.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem403'
          example:
            type: 'tag:lemmm.invalid,2026:problem:origin-not-allowed'
            title: Origin not allowed
            status: 403
            detail: cross-origin requests from https://elsewhere.example are not allowed (--cors-origins)
            instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
            errors: []
    OptionsAnswer:
      description: |
        Answered outside the operations, with no body: `OPTIONS` on a path of this document without
        preflight headers (`Allow` lists its methods), or a CORS preflight from an allowed origin, on any
        path (`Access-Control-Allow-Origin`, `-Methods`, `-Headers`, `-Max-Age`). Needs no token.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Allow:
          $ref: '#/components/headers/Allow-Optional'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
        Access-Control-Allow-Methods:
          $ref: '#/components/headers/Access-Control-Allow-Methods'
        Access-Control-Allow-Headers:
          $ref: '#/components/headers/Access-Control-Allow-Headers'
        Access-Control-Max-Age:
          $ref: '#/components/headers/Access-Control-Max-Age'
    NotFound:
      description: |
        Answered outside the operations: no resource at this path (any method but a CORS preflight). A
        body sent to an unknown path is read and discarded. (A POST with neither Content-Length nor
        Transfer-Encoding is answered `LengthRequired` before routing, even on an unknown path.)
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem404'
          examples:
            unknown_path:
              $ref: '#/components/examples/NotFoundProblem'
    MethodNotAllowed:
      description: |
        Answered outside the operations: a path of this document with a method it does not list (`GET`
        or `DELETE /forces`, `POST /healthz`, `PUT /model`, ...). `Allow` says which methods the path
        takes: `POST, OPTIONS` on the compute paths, `GET, HEAD, POST, OPTIONS` on `/model`, `GET, HEAD,
        OPTIONS` on the others. A body sent with
        the request is read and discarded. When the server requires a token, `GET` and `HEAD` on a compute
        path without it are answered `Unauthorized` instead.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Allow:
          $ref: '#/components/headers/Allow'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem405'
          examples:
            get_forces:
              $ref: '#/components/examples/MethodNotAllowedProblem'
    RequestTimeout:
      description: |
        The body did not arrive completely within the request time limit (`--request-timeout-s`, default
        120 s, counted from the request's first byte) or stalled for longer than the read timeout
        (`--read-timeout-s`, default 5 s) between two reads. The connection is closed after the answer.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Connection:
          $ref: '#/components/headers/Connection-Close'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem408'
          example:
            type: 'tag:lemmm.invalid,2026:problem:request-timeout'
            title: Request timeout
            status: 408
            detail: 'the request body did not arrive in time: the server allows 120 s per request (--request-timeout-s) and 5 s between two reads (--read-timeout-s)'
            instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
            errors: []
    LengthRequired:
      description: |
        Answered to a POST on any path (so also outside the operations) with neither `Content-Length` nor
        `Transfer-Encoding`: the server cannot tell where its body ends and refuses it at once, before any
        other check (Content-Type, size limit, token, and even the path). Chunked bodies are accepted and
        read under the same size limit.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem411'
          example:
            type: 'tag:lemmm.invalid,2026:problem:length-required'
            title: Length required
            status: 411
            detail: send the trial with a Content-Length header
            instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
            errors: []
    PayloadTooLarge:
      description: |
        Title `Payload too large`: the body (its `Content-Length`, or the bytes of a chunked or compressed
        body as they are read) exceeds `--max-body-bytes` (default 64 MiB); when the body was not read to its
        end, the connection is closed after a lingering close (the server reads and discards what the client
        still sends, for a bounded time and amount), so that a client that writes its whole body before it
        reads still receives this answer. Title `Too many values`: the body holds more JSON values (numbers,
        strings, arrays, objects, ...) than a trial of `--max-frames` frames can, 21 per frame plus 4096
        (2104096 by default), one error at `""`; found while parsing, so that a body of many tiny values
        cannot grow into a document many times its size. Title `Too many frames`: `time` has more entries
        than `--max-frames` (default 100000), one error at `/time`; checked once the body is parsed, before
        the trial is validated.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem413'
          examples:
            body_too_large:
              summary: A body over the limit of a server started with --max-body-bytes 4194304
              value:
                type: 'tag:lemmm.invalid,2026:problem:payload-too-large'
                title: Payload too large
                status: 413
                detail: the request body exceeds the server's limit of 4194304 bytes (--max-body-bytes); split the trial into shorter pieces
                instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
                errors: []
            too_many_frames:
              summary: A trial of 1000000 frames
              value:
                type: 'tag:lemmm.invalid,2026:problem:too-many-frames'
                title: Too many frames
                status: 413
                detail: The trial has 1000000 frames; this server computes at most 100000 per request (--max-frames). Split the trial into shorter pieces.
                instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
                errors:
                  - pointer: /time
                    code: too_many_frames
                    message: has 1000000 frames, above the limit of 100000
            too_many_values:
              summary: 30000 numbers in a body sent to a server started with --max-frames 1000
              value:
                type: 'tag:lemmm.invalid,2026:problem:too-many-values'
                title: Too many values
                status: 413
                detail: The request body holds more than 25096 JSON values, more than a trial of 1000 frames (--max-frames) can hold. Split the trial into shorter pieces.
                instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
                errors:
                  - pointer: ''
                    code: too_many_values
                    message: more than 25096 values
    UriTooLong:
      description: |
        Answered outside the operations, to any request whose request line (method, target and version)
        is longer than 8192 bytes.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem414'
          example:
            type: 'tag:lemmm.invalid,2026:problem:uri-too-long'
            title: URI too long
            status: 414
            detail: the request target is longer than the server accepts
            instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
            errors: []
    NotAcceptable:
      description: 'The `Accept` header allows none of `application/json`, `text/csv` and `text/x-opensim-storage`.'
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem406'
    UnsupportedMediaType:
      description: The Content-Type is not `application/json` (missing, `text/plain`, ...).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem415'
          examples:
            text_plain:
              $ref: '#/components/examples/UnsupportedMediaTypeProblem'
    InvalidTrial:
      description: |
        Well-formed JSON that is not a valid trial for this endpoint; `errors` lists every problem (at
        most 50), each with the JSON pointer of the offending value (`""` when the body is not an object).
        Two refusals come before the trial is validated and are listed alone: a key repeated in an object
        (each repetition, at its pointer; `detail` says so), and a number beyond the range of double
        precision (`1e400`; each such number, `detail`: "... beyond the range of double precision").
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem422'
          examples:
            several_problems:
              $ref: '#/components/examples/InvalidTrialProblem'
            duplicate_key:
              $ref: '#/components/examples/DuplicateKeyProblem'
    ServiceUnavailable:
      description: |
        Title `Server busy` (`Retry-After: 1`): the worker queue is full, or the request bodies being
        received by all connections would exceed `--max-inflight-body-bytes` (default 1 GiB; checked
        against `Content-Length`, or as a chunked body arrives; the connection is then closed); nothing was
        computed. Title `Request time limit exceeded` (`Retry-After: 5`): computing the frames did not
        finish within the request time limit (`--request-timeout-s`, default 120 s); `detail` says how many
        frames were done, none is returned: split the trial into shorter pieces.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Retry-After:
          $ref: '#/components/headers/Retry-After'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem503'
          examples:
            queue_full:
              summary: The worker queue is full
              value:
                type: 'tag:lemmm.invalid,2026:problem:server-busy'
                title: Server busy
                status: 503
                detail: the worker queue is full; retry shortly
                instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
                errors: []
            time_limit:
              summary: A 276-frame ipopt trial on a server started with --request-timeout-s 0.3
              value:
                type: 'tag:lemmm.invalid,2026:problem:time-limit-exceeded'
                title: Request time limit exceeded
                status: 503
                detail: 8 of 276 frames were computed within the server's limit of 0.3 s per request (--request-timeout-s); split the trial into shorter pieces
                instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
                errors: []
    InternalError:
      description: An unexpected internal error (`detail` gives the exception's message).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Lemmm-Version:
          $ref: '#/components/headers/X-Lemmm-Version'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Expose-Headers:
          $ref: '#/components/headers/Access-Control-Expose-Headers'
        Vary:
          $ref: '#/components/headers/Vary'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem500'
          example:
            type: 'tag:lemmm.invalid,2026:problem:internal-error'
            title: Internal server error
            status: 500
            detail: non-finite result at frame 12; please report the trial
            instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
            errors: []

  examples:
    GeometryTrialDegrees:
      summary: Three frames of joint angles in degrees, speeds derived
      value:
        time: [0.0, 0.014, 0.029]
        units:
          angle: deg
        foot_angles: joint
        coordinates:
          hip_flexion: [-2.4, -0.2, 2.3]
          knee_angle: [-46.7, -52.1, -56.9]
          ankle_angle: [-15.2, -16.4, -16.5]
        outputs: [mt_length, moment_arms]
    MuscleStateTrialFilm:
      summary: The first three frames of the bundled Winter trial (film foot angles, speeds given)
      value:
        time: [0.0, 0.014, 0.029]
        units:
          angle: rad
        foot_angles: film
        coordinates:
          hip_flexion: [-0.04189, -0.00349, 0.040143]
          knee_angle: [-0.815069, -0.909317, -0.993092]
          ankle_angle: [-0.26529, -0.28623, -0.28798]
          mtp_angle: [0.39554206, 0.35941097, 0.33612369]
        speeds:
          hip_flexion: [2.39, 2.89, 3.3]
          knee_angle: [-6.74, -6.23, -5.41]
          ankle_angle: [-2.29, -0.82, 0.54]
          mtp_angle: [-0.76686001, -2.07669425, -1.40616918]
        outputs: [fiber_length, tendon_strain, static_force, dynamic_force, state]
    ForcesTrialFilm:
      summary: The first three frames of the bundled Winter trial with sagittal torques
      value:
        time: [0.0, 0.014, 0.029]
        foot_angles: film
        coordinates:
          hip_flexion: [-0.04189, -0.00349, 0.040143]
          knee_angle: [-0.815069, -0.909317, -0.993092]
          ankle_angle: [-0.26529, -0.28623, -0.28798]
          mtp_angle: [0.39554206, 0.35941097, 0.33612369]
        speeds:
          hip_flexion: [2.39, 2.89, 3.3]
          knee_angle: [-6.74, -6.23, -5.41]
          ankle_angle: [-2.29, -0.82, 0.54]
          mtp_angle: [-0.76686001, -2.07669425, -1.40616918]
        torques:
          hip_flexion: [22.9, 17.8, 13.8]
          knee_angle: [7.0, 7.0, 6.0]
          ankle_angle: [1.6, 1.6, 1.5]
        outputs: [force, activation]
    ForcesTrialOptions:
      summary: Criterion, solver and reserves chosen explicitly
      value:
        time: [0.0, 0.014, 0.029]
        foot_angles: film
        coordinates:
          hip_flexion: [-0.04189, -0.00349, 0.040143]
          knee_angle: [-0.815069, -0.909317, -0.993092]
          ankle_angle: [-0.26529, -0.28623, -0.28798]
        speeds:
          hip_flexion: [2.39, 2.89, 3.3]
          knee_angle: [-6.74, -6.23, -5.41]
          ankle_angle: [-2.29, -0.82, 0.54]
        torques:
          hip_flexion: [22.9, 17.8, 13.8]
          knee_angle: [7.0, 7.0, 6.0]
          ankle_angle: [1.6, 1.6, 1.5]
        outputs: [force, activation]
        options:
          criterion:
            type: activation
            exponent: 3
          solver: dual_newton
          reserves:
            enabled: true
            optimal_torque_Nm: 1.0
    InvalidTrialProblem:
      summary: A trial with three problems
      description: |
        The answer of `POST /geometry` to
        `{"time": [0, 0.1, 0.1], "coordinates": {"knee_angle": [0, "x", 0], "knee": [0, 0, 0]}}`
        (also in `x-request`, which the contract tests send).
      x-request:
        path: /geometry
        body:
          time: [0, 0.1, 0.1]
          coordinates:
            knee_angle: [0, x, 0]
            knee: [0, 0, 0]
      value:
        type: 'tag:lemmm.invalid,2026:problem:invalid-trial'
        title: The trial is not valid
        status: 422
        detail: 3 problems in the request body; see errors[].pointer.
        instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
        errors:
          - pointer: /time/2
            code: not_increasing
            message: time must be strictly increasing (0.100000 s follows 0.100000 s)
          - pointer: /coordinates/knee
            code: unknown_key
            message: unknown coordinate; expected one of hip_flexion, hip_adduction, hip_rotation, knee_angle, ankle_angle, subtalar_angle, mtp_angle (optionally with OpenSim's _r or _l suffix)
          - pointer: /coordinates/knee_angle/1
            code: not_a_number
            message: must be a number, got a string
    MalformedJsonProblem:
      summary: A body cut short inside the time array
      description: |
        The answer of `POST /forces` to the 15 bytes `{"time": [0.0, ` (also in `x-request`, whose `text`
        the contract tests send as is): parsing broke at the second element of `time`.
      x-request:
        path: /forces
        text: '{"time": [0.0, '
      value:
        type: 'tag:lemmm.invalid,2026:problem:malformed-json'
        title: Malformed JSON
        status: 400
        detail: 'The request body is not valid JSON: [json.exception.parse_error.101] parse error at line 1, column 16: syntax error while parsing value - unexpected end of input; expected ''['', ''{'', or a literal'
        instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
        errors:
          - pointer: /time/1
            code: syntax
            message: 'not valid JSON here: [json.exception.parse_error.101] parse error at line 1, column 16: syntax error while parsing value - unexpected end of input; expected ''['', ''{'', or a literal'
    NestedTooDeeplyProblem:
      summary: "Arrays nested 33 levels deep (the body itself counting as level 1)"
      description: |
        The answer of `POST /forces` to `x-request.text`: `options` (level 2) holds 32 nested arrays, and the
        last of them opens level 33.
      x-request:
        method: "POST"
        path: "/forces"
        text: "{\"time\": [0], \"options\": [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]}"
      value:
        type: 'tag:lemmm.invalid,2026:problem:json-too-deep'
        title: "JSON nested too deeply"
        status: 400
        detail: "The request body nests arrays or objects more than 32 deep; a trial nests at most 4 deep."
        instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
        errors: [{"pointer": "/options/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0", "code": "too_deep", "message": "nesting deeper than 32 levels starts here"}]
    DuplicateKeyProblem:
      summary: "A coordinate given twice"
      description: |
        The answer of `POST /forces` to `x-request.text`, which gives `knee_angle` twice in `coordinates`.
      x-request:
        method: "POST"
        path: "/forces"
        text: "{\"time\": [0], \"coordinates\": {\"knee_angle\": [-0.5], \"knee_angle\": [-0.6]}, \"torques\": {\"knee_angle\": [5]}}"
      value:
        type: 'tag:lemmm.invalid,2026:problem:invalid-trial'
        title: "The trial is not valid"
        status: 422
        detail: "The request body repeats a key in an object; which value was meant is ambiguous (RFC 8259 section 4)."
        instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
        errors: [{"pointer": "/coordinates/knee_angle", "code": "duplicate_key", "message": "duplicate key: this key appears earlier in the same object"}]
    NotFoundProblem:
      summary: "An unknown path"
      description: |
        The answer to `GET /nope`.
      x-request:
        method: "GET"
        path: "/nope"
      value:
        type: 'tag:lemmm.invalid,2026:problem:not-found'
        title: "Not found"
        status: 404
        detail: "no resource at /nope (see GET /openapi.yaml)"
        instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
        errors: []
    MethodNotAllowedProblem:
      summary: "GET on a compute path"
      description: |
        The answer to `GET /forces` (with `Allow: POST, OPTIONS`).
      x-request:
        method: "GET"
        path: "/forces"
      value:
        type: 'tag:lemmm.invalid,2026:problem:method-not-allowed'
        title: "Method not allowed"
        status: 405
        detail: "GET is not supported on /forces; POST a trial"
        instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
        errors: []
    UnsupportedMediaTypeProblem:
      summary: "A trial sent as text/plain"
      description: |
        The answer of `POST /geometry` to a trial sent with `Content-Type: text/plain`.
      x-request:
        method: "POST"
        path: "/geometry"
        contentType: "text/plain"
        text: "{\"time\": [0]}"
      value:
        type: 'tag:lemmm.invalid,2026:problem:unsupported-media-type'
        title: "Unsupported media type"
        status: 415
        detail: "POST /geometry takes a JSON trial (Content-Type: application/json) or OpenSim files (multipart/form-data); got \"text/plain\""
        instance: 5b0e8a8c-2f6d-4c1e-9a3e-1d2c3b4a5f60
        errors: []
    GeometryResponseOneFrame:
      summary: "POST /geometry: one frame, `mt_length` only"
      description: |
        The answer to the request in `x-request` (which the contract tests send, comparing every number
        to 1e-9 relative).
      x-request:
        method: POST
        path: /geometry
        body:
          time: [0]
          coordinates: {"hip_flexion": [0.3], "knee_angle": [-0.5]}
          speeds: {"hip_flexion": [1], "knee_angle": [-2]}
          outputs: ["mt_length"]
      value:
        endpoint: "/geometry"
        model:
          name: "LEMMM"
          muscles: 43
        meta:
          api_version: "1"
          server_version: "0.1.0"
          git_commit: "0123456789abcdef0123456789abcdef01234567"
          model:
            name: "LEMMM"
            sha256: "17efa05b82c1301a4894960dc23ade70d833e970af99e512bcf2b8ccaf49b27a"
          sides: ["r"]
        time: [0]
        units:
          time: "s"
          coordinates: "rad"
          speeds: "rad/s"
          mt_length: "m"
        coordinates:
          hip_flexion: [0.3]
          hip_adduction: [0]
          hip_rotation: [0]
          knee_angle: [-0.5]
          ankle_angle: [0]
          subtalar_angle: [0]
          mtp_angle: [0]
          patella_angle: [0.2682611822306083]
        speeds:
          hip_flexion: [1]
          hip_adduction: [0]
          hip_rotation: [0]
          knee_angle: [-2]
          ankle_angle: [0]
          subtalar_angle: [0]
          mtp_angle: [0]
          patella_angle: [0.17893158505556683]
        muscles:
          glut_med1: {"mt_length": [0.12484097178607864]}
          glut_med2: {"mt_length": [0.13760880800210704]}
          glut_med3: {"mt_length": [0.11688025230609377]}
          glut_min1: {"mt_length": [0.08273578228043853]}
          glut_min2: {"mt_length": [0.08397695493343152]}
          glut_min3: {"mt_length": [0.08914643593295124]}
          glut_max1: {"mt_length": [0.21302479997127183]}
          glut_max2: {"mt_length": [0.22549787521885226]}
          glut_max3: {"mt_length": [0.257046789556942]}
          add_mag1: {"mt_length": [0.11798342512588536]}
          add_mag2: {"mt_length": [0.19922134302625302]}
          add_mag3: {"mt_length": [0.33838996948905536]}
          add_long: {"mt_length": [0.20558329780661555]}
          add_brev: {"mt_length": [0.13321665028903884]}
          pect: {"mt_length": [0.09687315867606006]}
          iliacus: {"mt_length": [0.19572731575109395]}
          psoas: {"mt_length": [0.24736308513288632]}
          quad_fem: {"mt_length": [0.07047480676329373]}
          gem: {"mt_length": [0.06445654386958971]}
          peri: {"mt_length": [0.13929887614344175]}
          rect_fem: {"mt_length": [0.42113623868380196]}
          semimem: {"mt_length": [0.4148779466239928]}
          semiten: {"mt_length": [0.466808564148765]}
          bifemlh: {"mt_length": [0.44667698155479657]}
          grac: {"mt_length": [0.44065013165768985]}
          sar: {"mt_length": [0.5510309156048407]}
          tfl: {"mt_length": [0.5292164077015981]}
          vas_med: {"mt_length": [0.19478898079712323]}
          vas_int: {"mt_length": [0.20484653437420214]}
          vas_lat: {"mt_length": [0.22261305194557218]}
          bifemsh: {"mt_length": [0.25173506923466216]}
          med_gas: {"mt_length": [0.4432311616359302]}
          lat_gas: {"mt_length": [0.43957495319119877]}
          soleus: {"mt_length": [0.2907302423209529]}
          tib_post: {"mt_length": [0.34537914633423283]}
          tib_ant: {"mt_length": [0.30378507609891636]}
          flex_dig: {"mt_length": [0.4332822956640758]}
          flex_hal: {"mt_length": [0.4201026580315732]}
          per_brev: {"mt_length": [0.21080346554122112]}
          per_long: {"mt_length": [0.3958144766296618]}
          per_tert: {"mt_length": [0.17820590867886416]}
          ext_dig: {"mt_length": [0.44167060859458357]}
          ext_hal: {"mt_length": [0.40987243982770194]}
        frames: {}
        warnings: []
    MuscleStateResponseOneFrame:
      summary: "POST /muscle-state: one frame, `dynamic_force` and `state`"
      description: |
        The answer to the request in `x-request` (which the contract tests send, comparing every number
        to 1e-9 relative).
      x-request:
        method: POST
        path: /muscle-state
        body:
          time: [0]
          coordinates: {"hip_flexion": [0.3], "knee_angle": [-0.5]}
          speeds: {"hip_flexion": [1], "knee_angle": [-2]}
          outputs: ["dynamic_force", "state"]
      value:
        endpoint: "/muscle-state"
        model:
          name: "LEMMM"
          muscles: 43
        meta:
          api_version: "1"
          server_version: "0.1.0"
          git_commit: "0123456789abcdef0123456789abcdef01234567"
          model:
            name: "LEMMM"
            sha256: "17efa05b82c1301a4894960dc23ade70d833e970af99e512bcf2b8ccaf49b27a"
          sides: ["r"]
        time: [0]
        units:
          time: "s"
          coordinates: "rad"
          speeds: "rad/s"
          dynamic_force: "N"
          state: "1"
        coordinates:
          hip_flexion: [0.3]
          hip_adduction: [0]
          hip_rotation: [0]
          knee_angle: [-0.5]
          ankle_angle: [0]
          subtalar_angle: [0]
          mtp_angle: [0]
          patella_angle: [0.2682611822306083]
        speeds:
          hip_flexion: [1]
          hip_adduction: [0]
          hip_rotation: [0]
          knee_angle: [-2]
          ankle_angle: [0]
          subtalar_angle: [0]
          mtp_angle: [0]
          patella_angle: [0.17893158505556683]
        muscles:
          glut_med1: {"dynamic_force": [555.6021506703299], "state": ["taut"]}
          glut_med2: {"dynamic_force": [416.90000486600974], "state": ["taut"]}
          glut_med3: {"dynamic_force": [498.004462379904], "state": ["taut"]}
          glut_min1: {"dynamic_force": [178.85358451992906], "state": ["taut"]}
          glut_min2: {"dynamic_force": [194.9170362683907], "state": ["taut"]}
          glut_min3: {"dynamic_force": [234.00340168901408], "state": ["taut"]}
          glut_max1: {"dynamic_force": [244.826138420947], "state": ["taut"]}
          glut_max2: {"dynamic_force": [446.0079375538192], "state": ["taut"]}
          glut_max3: {"dynamic_force": [398.4770520257701], "state": ["taut"]}
          add_mag1: {"dynamic_force": [271.0602119172692], "state": ["taut"]}
          add_mag2: {"dynamic_force": [131.47820613665712], "state": ["taut"]}
          add_mag3: {"dynamic_force": [216.78674169997174], "state": ["taut"]}
          add_long: {"dynamic_force": [299.7699648979158], "state": ["taut"]}
          add_brev: {"dynamic_force": [266.39629436532476], "state": ["taut"]}
          pect: {"dynamic_force": [139.2945491057349], "state": ["taut"]}
          iliacus: {"dynamic_force": [355.03724774758604], "state": ["taut"]}
          psoas: {"dynamic_force": [306.3675715959199], "state": ["taut"]}
          quad_fem: {"dynamic_force": [260.44313253520284], "state": ["taut"]}
          gem: {"dynamic_force": [113.56046244403862], "state": ["taut"]}
          peri: {"dynamic_force": [320.6793639400785], "state": ["taut"]}
          rect_fem: {"dynamic_force": [884.5322723049665], "state": ["taut"]}
          semimem: {"dynamic_force": [714.8124704877573], "state": ["taut"]}
          semiten: {"dynamic_force": [309.43662406664413], "state": ["taut"]}
          bifemlh: {"dynamic_force": [670.4493266140001], "state": ["taut"]}
          grac: {"dynamic_force": [96.61868962216192], "state": ["taut"]}
          sar: {"dynamic_force": [94.50640980855701], "state": ["taut"]}
          tfl: {"dynamic_force": [135.02368315605722], "state": ["taut"]}
          vas_med: {"dynamic_force": [1525.2583688938903], "state": ["taut"]}
          vas_int: {"dynamic_force": [1481.2369192345407], "state": ["taut"]}
          vas_lat: {"dynamic_force": [2224.2058656091303], "state": ["taut"]}
          bifemsh: {"dynamic_force": [349.4955312733175], "state": ["taut"]}
          med_gas: {"dynamic_force": [702.5670560515844], "state": ["taut"]}
          lat_gas: {"dynamic_force": [341.5745619293401], "state": ["taut"]}
          soleus: {"dynamic_force": [2453.2370417804154], "state": ["taut"]}
          tib_post: {"dynamic_force": [1234.9436272908333], "state": ["taut"]}
          tib_ant: {"dynamic_force": [548.565537214303], "state": ["taut"]}
          flex_dig: {"dynamic_force": [267.40091709606975], "state": ["taut"]}
          flex_hal: {"dynamic_force": [285.8539390365423], "state": ["taut"]}
          per_brev: {"dynamic_force": [341.0001754449093], "state": ["taut"]}
          per_long: {"dynamic_force": [722.4684150954508], "state": ["taut"]}
          per_tert: {"dynamic_force": [89.79105823109585], "state": ["taut"]}
          ext_dig: {"dynamic_force": [324.7234185103585], "state": ["taut"]}
          ext_hal: {"dynamic_force": [105.40421673061742], "state": ["taut"]}
        frames: {}
        warnings: []
    ForcesResponseOneFrame:
      summary: "POST /forces: one frame, a knee extension torque of 10 N m, `force` only"
      description: |
        The answer to the request in `x-request` (which the contract tests send, comparing every number
        to 1e-9 relative).
      x-request:
        method: POST
        path: /forces
        body:
          time: [0]
          coordinates: {"hip_flexion": [0.3], "knee_angle": [-0.5]}
          speeds: {"hip_flexion": [1], "knee_angle": [-2]}
          torques: {"knee_angle": [10]}
          outputs: ["force"]
      value:
        endpoint: "/forces"
        model:
          name: "LEMMM"
          muscles: 43
        meta:
          api_version: "1"
          server_version: "0.1.0"
          git_commit: "0123456789abcdef0123456789abcdef01234567"
          model:
            name: "LEMMM"
            sha256: "17efa05b82c1301a4894960dc23ade70d833e970af99e512bcf2b8ccaf49b27a"
          sides: ["r"]
          options:
            criterion: "activation"
            exponent: 2
            solver: "dual_newton"
            reserves: {"enabled": false, "optimal_torque_Nm": 1}
        time: [0]
        units:
          time: "s"
          coordinates: "rad"
          speeds: "rad/s"
          force: "N"
          frames.objective: "1"
          frames.max_activation: "1"
          frames.residuals: "N m"
        coordinates:
          hip_flexion: [0.3]
          hip_adduction: [0]
          hip_rotation: [0]
          knee_angle: [-0.5]
          ankle_angle: [0]
          subtalar_angle: [0]
          mtp_angle: [0]
          patella_angle: [0.2682611822306083]
        speeds:
          hip_flexion: [1]
          hip_adduction: [0]
          hip_rotation: [0]
          knee_angle: [-2]
          ankle_angle: [0]
          subtalar_angle: [0]
          mtp_angle: [0]
          patella_angle: [0.17893158505556683]
        muscles:
          glut_med1: {"force": [0]}
          glut_med2: {"force": [0]}
          glut_med3: {"force": [0]}
          glut_min1: {"force": [0]}
          glut_min2: {"force": [0]}
          glut_min3: {"force": [0]}
          glut_max1: {"force": [0]}
          glut_max2: {"force": [0]}
          glut_max3: {"force": [0]}
          add_mag1: {"force": [0]}
          add_mag2: {"force": [0]}
          add_mag3: {"force": [0]}
          add_long: {"force": [0]}
          add_brev: {"force": [0]}
          pect: {"force": [0]}
          iliacus: {"force": [0]}
          psoas: {"force": [0]}
          quad_fem: {"force": [0]}
          gem: {"force": [0]}
          peri: {"force": [0]}
          rect_fem: {"force": [17.847594248272888]}
          semimem: {"force": [0]}
          semiten: {"force": [0]}
          bifemlh: {"force": [0]}
          grac: {"force": [0]}
          sar: {"force": [0]}
          tfl: {"force": [0.08547904858932359]}
          vas_med: {"force": [47.16878545221684]}
          vas_int: {"force": [44.99302973275177]}
          vas_lat: {"force": [104.175965817294]}
          bifemsh: {"force": [0]}
          med_gas: {"force": [0]}
          lat_gas: {"force": [0]}
          soleus: {"force": [0]}
          tib_post: {"force": [0]}
          tib_ant: {"force": [0]}
          flex_dig: {"force": [0]}
          flex_hal: {"force": [0]}
          per_brev: {"force": [0]}
          per_long: {"force": [0]}
          per_tert: {"force": [0]}
          ext_dig: {"force": [0]}
          ext_hal: {"force": [0]}
        frames:
          status: ["optimal"]
          objective: [0.004480291461269112]
          iterations: [2]
          max_activation: [0.04683737572500463]
          residuals: {"knee_angle": [-7.105427357601002e-15]}
        warnings: []
    BundledModel:
      summary: The bundled model (data/models/lemmm.json)
      description: What `GET /model` answers with the bundled model (also in `x-request`, which the contract tests send).
      x-request:
        method: GET
        path: /model
      value:
        name: "LEMMM"
        description: "Lower-Extremity Muscle Mechanics Model of M. Sellberg's thesis (after Delp 1990): Table 4.2 translations, Table 4.3 coordinates, Appendix C Euler axes, Appendix D film-angle constants, and the Appendix F FORTRAN listing (Block Data curves, knee splines, muscle parameters; the 43 muscle routines' Data statements). Table 4.4 and the Block Data agree for all 172 muscle parameters. Coordinate ranges from OpenSim gait2392 (knee clipped to the spline knots). Lengths converted cm -> m, pennation in degrees as printed. See PROVENANCE.md for line numbers, repairs and gait2392 differences."
        coordinates:
          - {"id": "hip_flexion", "range_rad": [-2.0943951, 2.0943951]}
          - {"id": "hip_adduction", "range_rad": [-2.0943951, 2.0943951]}
          - {"id": "hip_rotation", "range_rad": [-2.0943951, 2.0943951]}
          - {"id": "knee_angle", "range_rad": [-2.0943951, 0.17453293]}
          - {"id": "ankle_angle", "range_rad": [-1.57079633, 1.57079633]}
          - {"id": "subtalar_angle", "range_rad": [-1.57079633, 1.57079633]}
          - {"id": "mtp_angle", "range_rad": [-1.57079633, 1.57079633]}
        torque_coordinates: ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle", "ankle_angle", "subtalar_angle"]
        muscles:
          - {"number": 1, "id": "glut_med1", "name": "gluteus medius 1", "max_isometric_force_N": 550, "optimal_fiber_length_m": 0.054, "pennation_angle_rad": 0.13962634015954636, "tendon_slack_length_m": 0.078, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 2, "id": "glut_med2", "name": "gluteus medius 2", "max_isometric_force_N": 380, "optimal_fiber_length_m": 0.084, "pennation_angle_rad": 0, "tendon_slack_length_m": 0.053, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 3, "id": "glut_med3", "name": "gluteus medius 3", "max_isometric_force_N": 435, "optimal_fiber_length_m": 0.065, "pennation_angle_rad": 0.3316125578789226, "tendon_slack_length_m": 0.053, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 4, "id": "glut_min1", "name": "gluteus minimus 1", "max_isometric_force_N": 180, "optimal_fiber_length_m": 0.068, "pennation_angle_rad": 0.17453292519943295, "tendon_slack_length_m": 0.016, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 5, "id": "glut_min2", "name": "gluteus minimus 2", "max_isometric_force_N": 190, "optimal_fiber_length_m": 0.056, "pennation_angle_rad": 0, "tendon_slack_length_m": 0.026, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 6, "id": "glut_min3", "name": "gluteus minimus 3", "max_isometric_force_N": 215, "optimal_fiber_length_m": 0.038, "pennation_angle_rad": 0.017453292519943295, "tendon_slack_length_m": 0.051, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 7, "id": "glut_max1", "name": "gluteus maximus 1", "max_isometric_force_N": 380, "optimal_fiber_length_m": 0.142, "pennation_angle_rad": 0.08726646259971647, "tendon_slack_length_m": 0.125, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 4}
          - {"number": 8, "id": "glut_max2", "name": "gluteus maximus 2", "max_isometric_force_N": 550, "optimal_fiber_length_m": 0.147, "pennation_angle_rad": 0, "tendon_slack_length_m": 0.127, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 4}
          - {"number": 9, "id": "glut_max3", "name": "gluteus maximus 3", "max_isometric_force_N": 370, "optimal_fiber_length_m": 0.144, "pennation_angle_rad": 0.08726646259971647, "tendon_slack_length_m": 0.145, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 4}
          - {"number": 10, "id": "add_mag1", "name": "adductor magnus 1", "max_isometric_force_N": 345, "optimal_fiber_length_m": 0.087, "pennation_angle_rad": 0.08726646259971647, "tendon_slack_length_m": 0.06, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 11, "id": "add_mag2", "name": "adductor magnus 2", "max_isometric_force_N": 310, "optimal_fiber_length_m": 0.121, "pennation_angle_rad": 0.05235987755982988, "tendon_slack_length_m": 0.13, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 12, "id": "add_mag3", "name": "adductor magnus 3", "max_isometric_force_N": 445, "optimal_fiber_length_m": 0.131, "pennation_angle_rad": 0.08726646259971647, "tendon_slack_length_m": 0.26, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 13, "id": "add_long", "name": "adductor longus", "max_isometric_force_N": 420, "optimal_fiber_length_m": 0.138, "pennation_angle_rad": 0.10471975511965977, "tendon_slack_length_m": 0.11, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 14, "id": "add_brev", "name": "adductor brevis", "max_isometric_force_N": 285, "optimal_fiber_length_m": 0.133, "pennation_angle_rad": 0, "tendon_slack_length_m": 0.02, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 15, "id": "pect", "name": "pectineus", "max_isometric_force_N": 175, "optimal_fiber_length_m": 0.133, "pennation_angle_rad": 0, "tendon_slack_length_m": 0.001, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 16, "id": "iliacus", "name": "iliacus", "max_isometric_force_N": 430, "optimal_fiber_length_m": 0.1, "pennation_angle_rad": 0.12217304763960307, "tendon_slack_length_m": 0.09, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 4}
          - {"number": 17, "id": "psoas", "name": "psoas", "max_isometric_force_N": 370, "optimal_fiber_length_m": 0.104, "pennation_angle_rad": 0.13962634015954636, "tendon_slack_length_m": 0.13, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 4}
          - {"number": 18, "id": "quad_fem", "name": "quadratus femoris", "max_isometric_force_N": 255, "optimal_fiber_length_m": 0.054, "pennation_angle_rad": 0, "tendon_slack_length_m": 0.024, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 19, "id": "gem", "name": "gemelli", "max_isometric_force_N": 110, "optimal_fiber_length_m": 0.024, "pennation_angle_rad": 0, "tendon_slack_length_m": 0.039, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 2}
          - {"number": 20, "id": "peri", "name": "piriformis", "max_isometric_force_N": 295, "optimal_fiber_length_m": 0.026, "pennation_angle_rad": 0.17453292519943295, "tendon_slack_length_m": 0.115, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "path_points": 3}
          - {"number": 21, "id": "rect_fem", "name": "rectus femoris", "max_isometric_force_N": 780, "optimal_fiber_length_m": 0.084, "pennation_angle_rad": 0.08726646259971647, "tendon_slack_length_m": 0.346, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle"], "path_points": 3}
          - {"number": 22, "id": "semimem", "name": "semimembranosus", "max_isometric_force_N": 1030, "optimal_fiber_length_m": 0.08, "pennation_angle_rad": 0.2617993877991494, "tendon_slack_length_m": 0.359, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle"], "path_points": 2}
          - {"number": 23, "id": "semiten", "name": "semitendinosus", "max_isometric_force_N": 330, "optimal_fiber_length_m": 0.201, "pennation_angle_rad": 0.08726646259971647, "tendon_slack_length_m": 0.262, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle"], "path_points": 4}
          - {"number": 24, "id": "bifemlh", "name": "biceps femoris (long head)", "max_isometric_force_N": 720, "optimal_fiber_length_m": 0.109, "pennation_angle_rad": 0, "tendon_slack_length_m": 0.341, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle"], "path_points": 2}
          - {"number": 25, "id": "grac", "name": "gracilis", "max_isometric_force_N": 110, "optimal_fiber_length_m": 0.352, "pennation_angle_rad": 0.05235987755982988, "tendon_slack_length_m": 0.14, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle"], "path_points": 3}
          - {"number": 26, "id": "sar", "name": "sartorius", "max_isometric_force_N": 105, "optimal_fiber_length_m": 0.579, "pennation_angle_rad": 0, "tendon_slack_length_m": 0.04, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle"], "path_points": 5}
          - {"number": 27, "id": "tfl", "name": "tensor fasciae latae", "max_isometric_force_N": 155, "optimal_fiber_length_m": 0.095, "pennation_angle_rad": 0.05235987755982988, "tendon_slack_length_m": 0.425, "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation", "knee_angle"], "path_points": 4}
          - {"number": 28, "id": "vas_med", "name": "vastus medialis", "max_isometric_force_N": 1295, "optimal_fiber_length_m": 0.089, "pennation_angle_rad": 0.08726646259971647, "tendon_slack_length_m": 0.126, "coordinates": ["knee_angle"], "path_points": 5}
          - {"number": 29, "id": "vas_int", "name": "vastus intermedius", "max_isometric_force_N": 1235, "optimal_fiber_length_m": 0.087, "pennation_angle_rad": 0.05235987755982988, "tendon_slack_length_m": 0.136, "coordinates": ["knee_angle"], "path_points": 4}
          - {"number": 30, "id": "vas_lat", "name": "vastus lateralis", "max_isometric_force_N": 1870, "optimal_fiber_length_m": 0.084, "pennation_angle_rad": 0.08726646259971647, "tendon_slack_length_m": 0.157, "coordinates": ["knee_angle"], "path_points": 5}
          - {"number": 31, "id": "bifemsh", "name": "biceps femoris (short head)", "max_isometric_force_N": 400, "optimal_fiber_length_m": 0.173, "pennation_angle_rad": 0.40142572795869574, "tendon_slack_length_m": 0.1, "coordinates": ["knee_angle"], "path_points": 2}
          - {"number": 32, "id": "med_gas", "name": "medial gastrocnemius", "max_isometric_force_N": 1115, "optimal_fiber_length_m": 0.045, "pennation_angle_rad": 0.29670597283903605, "tendon_slack_length_m": 0.408, "coordinates": ["knee_angle", "ankle_angle", "subtalar_angle"], "path_points": 4}
          - {"number": 33, "id": "lat_gas", "name": "lateral gastrocnemius", "max_isometric_force_N": 490, "optimal_fiber_length_m": 0.064, "pennation_angle_rad": 0.13962634015954636, "tendon_slack_length_m": 0.385, "coordinates": ["knee_angle", "ankle_angle", "subtalar_angle"], "path_points": 4}
          - {"number": 34, "id": "soleus", "name": "soleus", "max_isometric_force_N": 2830, "optimal_fiber_length_m": 0.03, "pennation_angle_rad": 0.4363323129985824, "tendon_slack_length_m": 0.268, "coordinates": ["ankle_angle", "subtalar_angle"], "path_points": 2}
          - {"number": 35, "id": "tib_post", "name": "tibialis posterior", "max_isometric_force_N": 1270, "optimal_fiber_length_m": 0.031, "pennation_angle_rad": 0.20943951023931953, "tendon_slack_length_m": 0.31, "coordinates": ["ankle_angle", "subtalar_angle"], "path_points": 4}
          - {"number": 36, "id": "tib_ant", "name": "tibialis anterior", "max_isometric_force_N": 600, "optimal_fiber_length_m": 0.098, "pennation_angle_rad": 0.08726646259971647, "tendon_slack_length_m": 0.223, "coordinates": ["ankle_angle", "subtalar_angle"], "path_points": 3}
          - {"number": 37, "id": "flex_dig", "name": "flexor digitorum longus", "max_isometric_force_N": 310, "optimal_fiber_length_m": 0.034, "pennation_angle_rad": 0.12217304763960307, "tendon_slack_length_m": 0.4, "coordinates": ["ankle_angle", "subtalar_angle", "mtp_angle"], "path_points": 8}
          - {"number": 38, "id": "flex_hal", "name": "flexor hallucis longus", "max_isometric_force_N": 320, "optimal_fiber_length_m": 0.043, "pennation_angle_rad": 0.17453292519943295, "tendon_slack_length_m": 0.38, "coordinates": ["ankle_angle", "subtalar_angle", "mtp_angle"], "path_points": 7}
          - {"number": 39, "id": "per_brev", "name": "peroneus brevis", "max_isometric_force_N": 350, "optimal_fiber_length_m": 0.05, "pennation_angle_rad": 0.08726646259971647, "tendon_slack_length_m": 0.161, "coordinates": ["ankle_angle", "subtalar_angle"], "path_points": 5}
          - {"number": 40, "id": "per_long", "name": "peroneus longus", "max_isometric_force_N": 755, "optimal_fiber_length_m": 0.049, "pennation_angle_rad": 0.17453292519943295, "tendon_slack_length_m": 0.345, "coordinates": ["ankle_angle", "subtalar_angle"], "path_points": 7}
          - {"number": 41, "id": "per_tert", "name": "peroneus tertius", "max_isometric_force_N": 90, "optimal_fiber_length_m": 0.079, "pennation_angle_rad": 0.22689280275926285, "tendon_slack_length_m": 0.1, "coordinates": ["ankle_angle", "subtalar_angle"], "path_points": 3}
          - {"number": 42, "id": "ext_dig", "name": "extensor digitorum longus", "max_isometric_force_N": 340, "optimal_fiber_length_m": 0.102, "pennation_angle_rad": 0.13962634015954636, "tendon_slack_length_m": 0.345, "coordinates": ["ankle_angle", "subtalar_angle", "mtp_angle"], "path_points": 6}
          - {"number": 43, "id": "ext_hal", "name": "extensor hallucis longus", "max_isometric_force_N": 110, "optimal_fiber_length_m": 0.111, "pennation_angle_rad": 0.10471975511965977, "tendon_slack_length_m": 0.305, "coordinates": ["ankle_angle", "subtalar_angle", "mtp_angle"], "path_points": 7}
