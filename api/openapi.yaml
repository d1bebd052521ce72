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

    ## Errors
    Every error is an RFC 9457 problem document (`application/problem+json`, schema `Problem`) whose
    `errors` lists the offending parts of the request body as JSON pointers (RFC 6901) with a message.
    A request body is validated as a whole before anything is computed, so a 422 lists every problem of
    the trial (at most 50; `detail` gives the total). Nothing is partially computed and silently returned.

    * 411: a POST (to any path) with neither `Content-Length` nor `Transfer-Encoding`: refused at once,
      ahead of every other check (chunked bodies are accepted);
    * 413: the body, sent with `Content-Length` or chunked, is larger than the server's limit
      (`--max-body-bytes`, default 16 MiB);
    * 415: the Content-Type is not `application/json` (parameters such as `charset` are allowed);
    * 400: the body is not JSON, with the JSON pointer of the place where parsing broke (or the HTTP
      request itself is malformed);
    * 422: well-formed JSON that is not a valid trial, including a number beyond the range of double
      precision (such as `1e400`) and the input limits (see `Trial`);
    * 404: any other path, **and any method not listed here on a listed path** (for instance `GET /forces`
      or `DELETE /healthz`): the server answers 404, not 405, with the `NotFound` problem;
    * 503: the worker queue is full (retry after `Retry-After` seconds);
    * 500: an unexpected internal error.

    The server also answers `HEAD` on the GET paths (same headers, no body).
servers:
  - url: /
    description: |
      Wherever `lemmm-server` runs (by default on port 8080 of every address; `--port`/`LEMMM_PORT` and
      `--host`/`LEMMM_HOST` change that).
security: []
tags:
  - name: compute
    description: The three stages of the model, computed over the frames of a trial.
  - name: service
    description: Liveness, the model description and this contract.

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
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/GeometryTrial'
            examples:
              joint_angles_in_degrees:
                $ref: '#/components/examples/GeometryTrialDegrees'
      responses:
        '200':
          description: The geometry of the 43 muscles, one value per frame.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/GeometryResponse'
        '400':
          $ref: '#/components/responses/MalformedJson'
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
          $ref: '#/components/responses/ServerBusy'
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
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/MuscleStateTrial'
            examples:
              film_angles_with_speeds:
                $ref: '#/components/examples/MuscleStateTrialFilm'
      responses:
        '200':
          description: The state of the 43 muscles, one value per frame.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/MuscleStateResponse'
        '400':
          $ref: '#/components/responses/MalformedJson'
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
          $ref: '#/components/responses/ServerBusy'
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
        is reported as such (status `infeasible`, warning `infeasible_frames`), never silently.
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
      responses:
        '200':
          description: Muscle forces and per-frame solver results.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ForcesResponse'
        '400':
          $ref: '#/components/responses/MalformedJson'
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
          $ref: '#/components/responses/ServerBusy'
  /healthz:
    get:
      tags: [service]
      operationId: getHealth
      summary: Liveness
      description: Answers as soon as the server listens; the model is loaded before that.
      responses:
        '200':
          description: The server is up.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
              example:
                status: ok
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
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ModelDescription'
  /openapi.yaml:
    get:
      tags: [service]
      operationId: getOpenApi
      summary: This contract
      description: The OpenAPI document, embedded in the server at build time from `api/openapi.yaml`.
      responses:
        '200':
          description: The OpenAPI 3.1 document, as YAML.
          content:
            application/yaml:
              schema:
                type: string

components:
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
        `/<block>/<key>`.
      type: object
      additionalProperties: false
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
        `mtp_angle` or any other key is a 422 at `/torques/<key>`.
      type: object
      additionalProperties: false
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
          description: The exponent p.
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
            consecutive times at least 1e-6 s apart.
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
          description: Number of muscles.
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
          description: The coordinates whose speeds were derived, in coordinate order.
          type: array
          minItems: 1
          uniqueItems: true
          items:
            $ref: '#/components/schemas/CoordinateId'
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
        order.
      type: object
      minProperties: 43
      maxProperties: 43
      propertyNames:
        $ref: '#/components/schemas/MuscleId'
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
        `speeds_derived`), `options_ignored` (`options` given to /geometry or /muscle-state).
      type: object
      additionalProperties: false
      required: [code, message]
      properties:
        code:
          type: string
          enum: [speeds_derived, options_ignored]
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
          $ref: '#/components/schemas/MuscleId'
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
      description: Per-frame results; only `/forces` has any, so this is an empty object.
      type: object
      maxProperties: 0
    TorqueSeries:
      description: Series keyed by constrained coordinate (those the trial gives a torque for), N m.
      type: object
      additionalProperties: false
      minProperties: 1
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
          description: Solver iterations.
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
    ComputeResponse:
      description: The parts every compute response has.
      type: object
      additionalProperties: false
      required: [endpoint, model, time, units, coordinates, speeds, muscles, frames, warnings]
      properties:
        endpoint:
          description: The path that computed the response.
          type: string
          enum: [/geometry, /muscle-state, /forces]
        model:
          $ref: '#/components/schemas/ResponseModel'
        time:
          description: The trial's times (s).
          $ref: '#/components/schemas/Series'
        units:
          $ref: '#/components/schemas/ResponseUnits'
        coordinates:
          $ref: '#/components/schemas/JointCoordinates'
        speeds:
          $ref: '#/components/schemas/JointSpeeds'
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
              $ref: '#/components/schemas/ForcesFrames'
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
      type: object
      additionalProperties: false
      required: [status, model, muscles, threads]
      properties:
        status:
          const: ok
        model:
          description: The loaded model's name.
          type: string
        muscles:
          description: Number of muscles of the model.
          type: integer
          const: 43
        threads:
          description: Worker threads computing frames (`--threads`).
          type: integer
          minimum: 1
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
          description: Number of path points (including conditional wrapping points).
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

    # ------------------------------------------------------------------ errors
    ProblemItem:
      type: object
      additionalProperties: false
      required: [pointer, message]
      properties:
        pointer:
          description: JSON pointer (RFC 6901) into the request body; `""` is the whole body.
          type: string
          format: json-pointer
        message:
          type: string
    Problem:
      description: RFC 9457 problem details with the list of offending fields.
      type: object
      additionalProperties: false
      required: [type, title, status, errors]
      properties:
        type:
          description: Always `about:blank` (the status code says it all).
          type: string
          const: about:blank
        title:
          description: Short summary of the problem type.
          type: string
        status:
          description: The HTTP status code.
          type: integer
        detail:
          description: Explanation of this occurrence.
          type: string
        errors:
          description: The offending parts of the request body (empty when the problem is not about its content).
          type: array
          items:
            $ref: '#/components/schemas/ProblemItem'
    Problem400:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - properties:
            status:
              const: 400
            errors:
              maxItems: 1
    Problem404:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail]
          properties:
            status:
              const: 404
            title:
              const: Not found
            errors:
              maxItems: 0
    Problem411:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail]
          properties:
            status:
              const: 411
            title:
              const: Length required
            errors:
              maxItems: 0
    Problem413:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail]
          properties:
            status:
              const: 413
            title:
              const: Payload too large
            errors:
              maxItems: 0
    Problem415:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail]
          properties:
            status:
              const: 415
            title:
              const: Unsupported media type
            errors:
              maxItems: 0
    Problem422:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail]
          properties:
            status:
              const: 422
            title:
              const: The trial is not valid
            errors:
              minItems: 1
              maxItems: 50
    Problem500:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - properties:
            status:
              const: 500
            errors:
              maxItems: 0
    Problem503:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - required: [detail]
          properties:
            status:
              const: 503
            title:
              const: Server busy
            errors:
              maxItems: 0

  responses:
    MalformedJson:
      description: |
        The body is not valid JSON (title `Malformed JSON`): one error, whose `pointer` is the JSON pointer
        of the value being read where parsing broke (`message` and `detail` give the parser's message, with
        line and column). Within an array that is the element being read (`{"time": [0.0, ` → `/time/1`;
        `NaN` as the second value of `coordinates.knee_angle` → `/coordinates/knee_angle/1`), within an
        object the member whose key was read last; `""` when the body is not JSON at all (`not json`, an
        empty body) or has something after a complete JSON value. Also answered, with title
        `HTTP error 400`, no `detail` and no errors, when the HTTP request itself is malformed (for instance
        a body shorter than its Content-Length, answered after the server's 5 s read timeout).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem400'
          examples:
            truncated_body:
              $ref: '#/components/examples/MalformedJsonProblem'
    LengthRequired:
      description: |
        A POST with neither `Content-Length` nor `Transfer-Encoding`: the server cannot tell where its body
        ends and refuses it at once, before any other check (Content-Type, size limit, and even the path: a
        POST to an unknown path is answered 411 too). Chunked bodies are accepted and read under the same
        size limit.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem411'
          example:
            type: about:blank
            title: Length required
            status: 411
            detail: send the trial with a Content-Length header
            errors: []
    PayloadTooLarge:
      description: The body is larger than the server's limit (`--max-body-bytes`).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem413'
    UnsupportedMediaType:
      description: The Content-Type is not `application/json` (missing, `text/plain`, ...).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem415'
    InvalidTrial:
      description: |
        Well-formed JSON that is not a valid trial for this endpoint; `errors` lists every problem (at
        most 50), each with the JSON pointer of the offending value (`""` when the body is not an object).
        A number beyond the range of double precision (`1e400`) is the one exception: parsing stops there,
        so it is the only error listed (`detail`: "a number in the body is beyond the range of double
        precision").
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem422'
          examples:
            several_problems:
              $ref: '#/components/examples/InvalidTrialProblem'
    NotFound:
      description: |
        No resource: an unknown path, or a method the path does not support (the server answers 404, not
        405). Not listed under each operation, since the server answers it outside them. A body sent to an
        unknown path is read and discarded. (A POST with neither Content-Length nor Transfer-Encoding is
        answered `LengthRequired` before routing, even on an unknown path.)
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem404'
          example:
            type: about:blank
            title: Not found
            status: 404
            detail: no resource at /forces (see GET /openapi.yaml)
            errors: []
    ServerBusy:
      description: The worker queue is full; nothing was computed.
      headers:
        Retry-After:
          description: Seconds to wait before retrying.
          schema:
            type: integer
            minimum: 1
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem503'
    InternalError:
      description: An unexpected internal error (`detail` gives the exception's message).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem500'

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
        type: about:blank
        title: The trial is not valid
        status: 422
        detail: 3 problems in the request body; see errors[].pointer.
        errors:
          - pointer: /time/2
            message: time must be strictly increasing (0.100000 s follows 0.100000 s)
          - pointer: /coordinates/knee
            message: unknown coordinate; expected one of hip_flexion, hip_adduction, hip_rotation, knee_angle, ankle_angle, subtalar_angle, mtp_angle
          - pointer: /coordinates/knee_angle/1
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
        type: about:blank
        title: Malformed JSON
        status: 400
        detail: 'The request body is not valid JSON: [json.exception.parse_error.101] parse error at line 1, column 16: syntax error while parsing value - unexpected end of input; expected ''['', ''{'', or a literal'
        errors:
          - pointer: /time/1
            message: 'not valid JSON here: [json.exception.parse_error.101] parse error at line 1, column 16: syntax error while parsing value - unexpected end of input; expected ''['', ''{'', or a literal'
