openapi: 3.1.0
info:
  title: sceamd
  version: 0.1.0
  summary: Headless mapping service for indoor exploration (SCEAM / iSCEAM).
  description: |
    A client keeps mapping sessions in the daemon: it loads a floor plan or streams laser
    scans with odometry, and reads back maps (polygon, occupancy grid, trajectory), the
    Gaussian-process visibility mesh and the viewpoints worth scanning from.

    Conventions: metres, radians, seconds; a right-handed map frame; a pose is
    `{x, y, theta}`; JSON keys are snake_case; message shapes follow ROS where one exists
    (`sensor_msgs/LaserScan`, `nav_msgs/OccupancyGrid`); polygons are GeoJSON in map
    coordinates.

    Errors are `application/problem+json` (RFC 9457) with `type`, `title`, `status`,
    `detail`, and `field` naming the offending part of the request
    (`config.viewpoints.gp.length_scale_m`, `scans[3].ranges`). A rejected request never
    changes a session.

    Durability: a 2xx for a scan or a floor plan means it is committed to the daemon's
    SQLite journal; a restarted daemon (even after `kill -9`) replays it and serves the
    same revision and maps.

    Authentication: when the daemon runs with `--token` (or `SCEAM_TOKEN`), every
    mutating route needs `Authorization: Bearer <token>`; reads too with
    `--protect-reads`. Without a token no route needs one.
servers:
  - url: http://127.0.0.1:8080
tags:
  - name: sessions
  - name: maps
  - name: renders
  - name: system
components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
  parameters:
    SessionId:
      name: id
      in: path
      required: true
      schema: {type: string, pattern: '^[A-Za-z0-9_-]{1,64}$'}
  headers:
    Revision:
      description: The session's revision the body was made from.
      schema: {type: string, pattern: '^[0-9]+$'}
    ETag:
      description: Changes with the revision; send it back in If-None-Match for a 304.
      schema: {type: string}
  responses:
    BadRequest:
      description: The request cannot be read (syntax, types, missing or unknown keys).
      content:
        application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}
    Unauthorized:
      description: A token is configured and the request did not present it.
      headers:
        WWW-Authenticate: {schema: {type: string}}
      content:
        application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}
    NotFound:
      description: No such session (or route).
      content:
        application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}
    MethodNotAllowed:
      description: The path exists, with other methods (listed in Allow).
      headers:
        Allow: {schema: {type: string}}
      content:
        application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}
    Conflict:
      description: >-
        The request conflicts with the session's state: a scan seq that goes backwards,
        no map yet, or the daemon's session limit.
      content:
        application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}
    PayloadTooLarge:
      description: The body is larger than the daemon's `--max-body-mb` (chunked or not).
      content:
        application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}
    UnsupportedMediaType:
      description: The body's Content-Type is not one this route reads.
      content:
        application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}
    Unprocessable:
      description: Well-formed, but a value breaks a rule (range, geometry, size limit).
      content:
        application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}
    Unavailable:
      description: The journal could not store the change; nothing was applied.
      content:
        application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}
    NotModified:
      description: The client's If-None-Match names the current revision.
    StreamsFull:
      description: >-
        Every event stream slot (`--max-streams`) is taken; retry after the given
        seconds. Streams are capped so that they never starve other requests.
      headers:
        Retry-After: {schema: {type: string, pattern: '^[0-9]+$'}}
      content:
        application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}
  schemas:
    Problem:
      type: object
      required: [type, title, status, detail]
      additionalProperties: false
      properties:
        type: {type: string, pattern: '^urn:sceam:problem:[a-z-]+$'}
        title: {type: string}
        status: {type: integer, minimum: 400, maximum: 599}
        detail: {type: string}
        instance: {type: string, description: The request path.}
        field: {type: string, description: The offending part of the request.}
    Point:
      type: array
      description: '[x, y] in metres.'
      items: {type: number}
      minItems: 2
      maxItems: 2
    Bounds:
      type: object
      required: [min, max]
      additionalProperties: false
      properties:
        min: {$ref: '#/components/schemas/Point'}
        max: {$ref: '#/components/schemas/Point'}
    Pose:
      type: object
      required: [x, y, theta]
      additionalProperties: false
      properties:
        x: {type: number}
        y: {type: number}
        theta: {type: number, description: radians, counter-clockwise}
    MatchStatus:
      type: string
      description: >-
        What the scan matcher did. Every status but `matched` means the pose is the
        odometry prior; the scan updates the maps either way.
      enum: [matched, first_scan, disabled, too_few_points, not_converged, rejected_fitness,
             rejected_correction]

    # ---- session configuration: core's option structs, field for field ----
    SessionConfig:
      type: object
      description: >-
        Core's per-component options. Absent keys keep core's defaults (see
        `sceamd --print-config`); unknown keys are a 400, values out of range a 422.
        GET returns the complete effective config.
      additionalProperties: false
      properties:
        viewpoints: {$ref: '#/components/schemas/ViewpointOptions'}
        mapping: {$ref: '#/components/schemas/MapperOptions'}
        exploration: {$ref: '#/components/schemas/ExplorationOptions'}
    ExplorationOptions:
      type: object
      description: >-
        The decision layer: the strategy a plan uses unless the request names another,
        SCEAM's trajectory memory and completion rule, iSCEAM's informative mesh, the
        frontier baselines, and how goals are reached and ordered (A* on an inflated
        planning grid, Held-Karp or ant colony).
      additionalProperties: false
      properties:
        strategy: {$ref: '#/components/schemas/StrategyName'}
        memory:
          type: object
          additionalProperties: false
          properties:
            search_radius_m: {type: number, minimum: 0, maximum: 1000}
            radius_decay: {type: number, minimum: 0, maximum: 1}
            min_search_radius_m: {type: number, minimum: 0, maximum: 1000}
            arrival_radius_m: {type: number, minimum: 0, maximum: 1000}
        completion:
          type: object
          description: >-
            What SCEAM and iSCEAM do once their memory has no viewpoint left: with
            `frontiers`, go to the cheapest reachable frontier; done only when none is left.
          additionalProperties: false
          properties:
            frontiers: {type: boolean}
            frontier: {$ref: '#/components/schemas/FrontierOptions'}
            left_behind_radius_m:
              type: number
              minimum: 0
              maximum: 100
              description: >-
                With `frontiers` on, while viewpoints are left: the reachable frontiers
                this near the robot or a goal it reached, and farther than this from every
                viewpoint left, join the viewpoints' tour as goals of kind `frontier`, so
                that the robot clears a room's corners while it is near, not at the end.
                0 turns it off.
        isceam:
          type: object
          additionalProperties: false
          properties:
            informative:
              type: object
              description: The GP over the grid's uncertain cells (p_low < p < p_high).
              additionalProperties: false
              properties:
                p_low: {type: number, minimum: 0, maximum: 1}
                p_high: {type: number, minimum: 0, maximum: 1}
                max_samples: {type: integer, minimum: 1, maximum: 5000}
                seed: {type: integer, minimum: 0}
                gp:
                  type: object
                  additionalProperties: false
                  properties:
                    kernel: {type: string, enum: [matern52, rbf]}
                    length_scale_m: {type: number, minimum: 0.01, maximum: 100}
                    signal_variance: {type: number, minimum: 0.000001, maximum: 1000000}
                    noise_variance: {type: number, minimum: 1.0e-10, maximum: 1000}
                    prior_mean: {type: string, enum: [zero, depth]}
            informative_weight: {type: number, minimum: 0, maximum: 1000}
            zeta: {type: number, minimum: 0, maximum: 1}
            peak_min_distance_m: {type: number, minimum: 0, maximum: 100}
            fallback_radius_m: {type: number, minimum: 0, maximum: 100}
        frontier: {$ref: '#/components/schemas/FrontierOptions'}
        goals:
          type: object
          additionalProperties: false
          properties:
            paths:
              type: object
              additionalProperties: false
              properties:
                resolution_m: {type: number, minimum: 0.01, maximum: 10}
                robot_radius_m: {type: number, minimum: 0, maximum: 10}
                thresholds: {$ref: '#/components/schemas/CellThresholds'}
                unknown_is_traversable: {type: boolean}
                goal_snap_radius_m: {type: number, minimum: 0, maximum: 100}
                squeeze_radius_m:
                  description: >-
                    Goals no path reaches with robot_radius_m are searched again with this
                    clearance; those it reaches are planned after the others, with
                    clearance_m set. 0 (the default), or a value not below robot_radius_m,
                    turns it off: the robot's safety margin is its owner's to give up.
                  type: number
                  minimum: 0
                  maximum: 10
            order:
              type: object
              additionalProperties: false
              properties:
                exact_max_goals: {type: integer, minimum: 0, maximum: 16}
                ant_colony:
                  type: object
                  additionalProperties: false
                  properties:
                    variant: {type: string, enum: [elitist, colony_system, max_min]}
                    colony_size: {type: integer, minimum: 1, maximum: 1000}
                    iterations: {type: integer, minimum: 1, maximum: 100000}
                    alpha: {type: number, minimum: 0, maximum: 100}
                    beta: {type: number, minimum: 0, maximum: 100}
                    rho: {type: number, minimum: 0, maximum: 1}
                    deposit: {type: number, minimum: 0, maximum: 1000000}
                    elitist_weight: {type: number, minimum: 0, maximum: 1000000}
                    exploitation: {type: number, minimum: 0, maximum: 1}
                    local_evaporation: {type: number, minimum: 0, maximum: 1}
                    max_min_best_chance: {type: number, minimum: 0, maximum: 1}
                    two_opt_each_iteration: {type: boolean}
                    stagnation_iterations: {type: integer, minimum: 0, maximum: 100000}
                    seed: {type: integer, minimum: 0}
            blacklist_radius_m: {type: number, minimum: 0, maximum: 100}
            id_match_radius_m: {type: number, minimum: 0, maximum: 100}
    FrontierOptions:
      type: object
      description: >-
        Frontier goals as explore_lite scores them: potential_scale x path length -
        gain_scale x frontier size (the presets set both scales).
      additionalProperties: false
      properties:
        detection:
          type: object
          additionalProperties: false
          properties:
            min_frontier_size_m: {type: number, minimum: 0, maximum: 100}
            thresholds: {$ref: '#/components/schemas/CellThresholds'}
            free_below: {type: number, minimum: 0, maximum: 1}
            start_search_radius_m: {type: number, minimum: 0, maximum: 100}
        potential_scale: {type: number, minimum: 0, maximum: 1000000}
        gain_scale: {type: number, minimum: 0, maximum: 1000000}
        goal_cell:
          type: string
          enum: [closest, middle]
          description: >-
            Where on a frontier to go. A middle that cannot be reached (a doorway seen
            edge-on) falls back to the frontier's cell closest to the robot.
        reopened_radius_m:
          type: number
          minimum: 0
          maximum: 100
          description: >-
            A frontier goal that went from the map (seen through, or closed: a wall's
            face that grazing beams wore open and a head-on beam shut) while the robot
            could still drive to it keeps frontiers this near it out of every later
            plan: what comes back there is worn open again as the robot drives off, and
            going back shuts it again. 0 turns it off.
    CellThresholds:
      type: object
      additionalProperties: false
      properties:
        occupied: {type: number, minimum: 0, maximum: 1}
    StrategyName:
      type: string
      enum: [sceam, isceam, nearest_frontier, information_greedy, hybrid25, hybrid50, hybrid75]
    ViewpointOptions:
      type: object
      additionalProperties: false
      properties:
        preset:
          type: string
          enum: [defaults, method]
          description: >-
            Starting point applied before the other keys: `defaults` (ours) or `method`
            (the paper's exact settings). Not echoed back.
        prep:
          type: object
          additionalProperties: false
          properties:
            buffer_m:
              type: number
              minimum: -5
              maximum: 5
              description: >-
                beta; 0 disables. Applied to a floor plan's polygons only: a scan map's
                polygons come buffered by mapping.polygon.buffer_m already, and a second
                buffer would close 0.8 m doors.
            simplify_tolerance_m: {type: number, minimum: 0, maximum: 1, description: 'gamma'}
        sampling:
          type: object
          additionalProperties: false
          properties:
            samples: {type: integer, minimum: 1, maximum: 5000}
            samples_per_m2: {type: number, minimum: 0, maximum: 100}
            min_samples: {type: integer, minimum: 1, maximum: 5000}
            max_samples: {type: integer, minimum: 1, maximum: 5000}
            seed: {type: integer, minimum: 0}
        depth:
          type: object
          additionalProperties: false
          properties:
            method: {type: string, enum: [kd_tree, exact]}
            boundary_spacing_m: {type: number, minimum: 0.005, maximum: 1}
        gp:
          type: object
          additionalProperties: false
          properties:
            kernel: {type: string, enum: [matern52, rbf]}
            length_scale_m: {type: number, minimum: 0.01, maximum: 100}
            signal_variance: {type: number, minimum: 1.0e-6, maximum: 1000000}
            noise_variance: {type: number, minimum: 1.0e-10, maximum: 1000}
            prior_mean: {type: string, enum: [zero, depth]}
        mesh:
          type: object
          additionalProperties: false
          properties:
            size: {type: integer, minimum: 2, maximum: 1000}
            cell_size_m: {type: number, minimum: 0, maximum: 100}
            max_size: {type: integer, minimum: 2, maximum: 1000}
            compute_variance: {type: boolean}
        peaks:
          type: object
          additionalProperties: false
          properties:
            rule: {type: string, enum: [local_maximum, prominence]}
            normalize_over: {type: string, enum: [whole_mesh, interior]}
            min_distance_cells: {type: integer, minimum: -1, maximum: 1000}
            min_distance_fraction: {type: number, minimum: 0, maximum: 1}
            threshold_abs: {type: number, minimum: -1, maximum: 1}
            threshold_rel: {type: number, minimum: 0, maximum: 1}
            exclude_border: {type: boolean}
            min_prominence_m: {type: number, minimum: 0, maximum: 100}
            min_depth_m: {type: number, minimum: 0, maximum: 100}
            coverage_radius_m: {type: number, minimum: 0, maximum: 1000}
            plateau_tolerance_m:
              type: number
              minimum: 0
              maximum: 100
              description: >-
                Above 0, each peak moves to the most central cell of its plateau (the cells
                joined to it no more than this far below it), so that a long room's flat
                ridge gives its middle. 0 keeps the highest cell, as the method does.
    MapperOptions:
      type: object
      additionalProperties: false
      properties:
        sensor_offset:
          type: object
          description: The laser's pose in the robot frame.
          additionalProperties: false
          properties:
            x: {type: number, minimum: -10, maximum: 10}
            y: {type: number, minimum: -10, maximum: 10}
            theta: {type: number, minimum: -6.283185307179586, maximum: 6.283185307179586}
        use_scan_matching: {type: boolean}
        matcher:
          type: object
          additionalProperties: false
          properties:
            icp:
              type: object
              additionalProperties: false
              properties:
                max_correspondence_distance_m: {type: number, minimum: 0.001, maximum: 10}
                max_iterations: {type: integer, minimum: 1, maximum: 1000}
                transformation_epsilon_m2: {type: number, minimum: 0, maximum: 1}
                rotation_epsilon_rad: {type: number, minimum: 0, maximum: 1}
                relative_mse_epsilon: {type: number, minimum: 0, maximum: 1}
                huber_m: {type: number, minimum: 0, maximum: 10}
                point_sigma_m: {type: number, minimum: 0.0001, maximum: 10}
                max_normal_angle_rad: {type: number, minimum: 0, maximum: 3.141592653589793}
                inlier_distance_m: {type: number, minimum: 0.001, maximum: 10}
            decimation_m: {type: number, minimum: 0, maximum: 10}
            max_range_m: {type: number, minimum: 0.1, maximum: 100}
            min_points: {type: integer, minimum: 1, maximum: 10000}
            keyframe_translation_m: {type: number, minimum: 0, maximum: 100}
            keyframe_rotation_rad: {type: number, minimum: 0, maximum: 6.283185307179586}
            local_map_radius_m: {type: number, minimum: 0.1, maximum: 1000}
            rebuild_distance_m: {type: number, minimum: 0.01, maximum: 1000}
            max_recent_points: {type: integer, minimum: 1, maximum: 1000000}
            map_spacing_m: {type: number, minimum: 0.001, maximum: 10}
            min_inlier_fraction: {type: number, minimum: 0, maximum: 1}
            max_inlier_rms_m: {type: number, minimum: 0, maximum: 10}
            max_correction_m: {type: number, minimum: 0, maximum: 100}
            max_correction_rad: {type: number, minimum: 0, maximum: 6.283185307179586}
        grid:
          type: object
          additionalProperties: false
          properties:
            resolution_m: {type: number, minimum: 0.01, maximum: 10}
            hit_log_odds: {type: number, minimum: 0, maximum: 20}
            miss_log_odds: {type: number, minimum: -20, maximum: 0}
            min_log_odds: {type: number, minimum: -50, maximum: 0}
            max_log_odds: {type: number, minimum: 0, maximum: 50}
            hit_depth_m: {type: number, minimum: 0, maximum: 1}
            no_return_clears:
              type: boolean
              description: A no-return beam clears up to range_max.
            no_return_clear_m:
              type: number
              minimum: 0
              maximum: 100
              description: >-
                Otherwise a no-return beam whose both neighbours returned nothing clears
                this far (a fan through a door into a hall deeper than the range); a lone
                dropout clears nothing. 0 (the default) turns it off.
            max_cells:
              type: integer
              minimum: 1
              maximum: 16000000
              description: Capped by the daemon's --max-grid-cells.
            region:
              description: A fixed extent instead of growth; null grows with the robot.
              oneOf:
                - type: 'null'
                - $ref: '#/components/schemas/Bounds'
            occupied_threshold: {type: number, minimum: 0, maximum: 1}
            free_threshold: {type: number, minimum: 0, maximum: 1}
        polygon:
          type: object
          additionalProperties: false
          properties:
            keyframe_translation_m: {type: number, minimum: 0, maximum: 100}
            keyframe_rotation_rad: {type: number, minimum: 0, maximum: 6.283185307179586}
            simplify_tolerance_m: {type: number, minimum: 0, maximum: 1}
            buffer_m: {type: number, minimum: -5, maximum: 5}
            max_range_m:
              description: null is no limit.
              oneOf:
                - type: 'null'
                - {type: number, minimum: 0.1, maximum: 100}
        trajectory:
          type: object
          additionalProperties: false
          properties:
            node_spacing_m: {type: number, minimum: 0.01, maximum: 100}

    # ---- sessions ----
    CreateSession:
      type: object
      additionalProperties: false
      properties:
        name: {type: string, maxLength: 200}
        config: {$ref: '#/components/schemas/SessionConfig'}
    SummaryFields:
      type: object
      required: [id, name, created_at, revision, status, map_source, scan_count, last_seq,
                 rejected_matches, free_area_m2, trajectory_length_m, pose]
      properties:
        id: {type: string}
        name: {type: string}
        created_at: {type: string, format: date-time}
        revision:
          type: integer
          minimum: 0
          description: Changes whenever a map changes; caches are keyed by it.
        status:
          type: string
          enum: [empty, floor_plan, mapping]
          description: 'empty: nothing loaded; floor_plan: a plan, no scans; mapping: scans arrived.'
        map_source:
          type: string
          enum: [none, floor_plan, scans]
          description: Where the polygon map comes from (a floor plan wins over scans).
        scan_count: {type: integer, minimum: 0}
        last_seq: {type: ['integer', 'null'], minimum: 0}
        rejected_matches: {type: integer, minimum: 0}
        free_area_m2:
          type: number
          minimum: 0
          description: Of the occupancy grid once scans arrived, else of the floor plan.
        trajectory_length_m: {type: number, minimum: 0}
        pose:
          description: The last corrected pose; null before the first scan.
          oneOf:
            - type: 'null'
            - $ref: '#/components/schemas/Pose'
    SessionSummary:
      allOf: [{$ref: '#/components/schemas/SummaryFields'}]
      unevaluatedProperties: false
    SessionDetail:
      allOf: [{$ref: '#/components/schemas/SummaryFields'}]
      required: [config]
      properties:
        config: {$ref: '#/components/schemas/SessionConfig'}
      unevaluatedProperties: false
    SessionList:
      type: object
      required: [sessions]
      additionalProperties: false
      properties:
        sessions:
          type: array
          items: {$ref: '#/components/schemas/SessionSummary'}

    # ---- scans ----
    Scan:
      type: object
      description: >-
        sensor_msgs/LaserScan plus the odometry pose at its stamp. A no-return beam is
        null; readings outside [range_min, range_max] are no-returns too, not errors.
      required: [angle_min, angle_increment, range_min, range_max, ranges, pose]
      additionalProperties: false
      properties:
        seq:
          type: integer
          minimum: 0
          description: >-
            Makes retries idempotent: a seq the session applied is acknowledged again and
            not applied; one below the last applied that never was is a 409. Without
            seq the session numbers the scan.
        stamp: {type: number, description: seconds}
        angle_min: {type: number}
        angle_max: {type: number, description: The last beam's angle; derived when absent.}
        angle_increment: {type: number, exclusiveMinimum: 0}
        range_min: {type: number, minimum: 0}
        range_max: {type: number, maximum: 100}
        ranges:
          type: array
          minItems: 1
          maxItems: 10000
          items: {type: ['number', 'null']}
        intensities:
          type: array
          items: {type: number}
        pose: {$ref: '#/components/schemas/Pose'}
    ScanBatch:
      type: object
      required: [scans]
      additionalProperties: false
      properties:
        scans:
          type: array
          minItems: 1
          maxItems: 1000
          items: {$ref: '#/components/schemas/Scan'}
    ScanAck:
      type: object
      required: [seq, pose, match, revision, duplicate]
      additionalProperties: false
      properties:
        seq: {type: integer, minimum: 0}
        pose: {$ref: '#/components/schemas/Pose'}
        match: {$ref: '#/components/schemas/MatchStatus'}
        revision: {type: integer, minimum: 0, description: The revision right after this scan.}
        duplicate: {type: boolean, description: 'A retry: acknowledged again, not applied.'}
    ScanBatchResult:
      type: object
      required: [revision, applied, duplicates, scans]
      additionalProperties: false
      properties:
        revision: {type: integer, minimum: 0}
        applied: {type: integer, minimum: 0}
        duplicates: {type: integer, minimum: 0}
        scans:
          type: array
          items: {$ref: '#/components/schemas/ScanAck'}

    # ---- floor plans ----
    PolygonFloorPlan:
      type: object
      description: >-
        `{"outer": [[x, y], ...], "holes": [[[x, y], ...], ...]}`, a GeoJSON Polygon,
        MultiPolygon or a Feature holding one, or HouseExpo JSON (`verts`).
    RasterFloorPlan:
      type: object
      description: A ROS map_server map as JSON, the YAML's keys beside the image.
      required: [image_base64, resolution, origin]
      additionalProperties: false
      properties:
        image_base64: {type: string, description: PGM (P2/P5) or PNG, base64 or a data URL.}
        image: {type: string, description: The YAML's file name; ignored.}
        resolution: {type: number, minimum: 0.001, description: Metres per pixel; finer than 1 mm is refused.}
        origin:
          type: array
          items: {type: number}
          minItems: 2
          maxItems: 3
        negate: {oneOf: [{type: boolean}, {type: integer, enum: [0, 1]}]}
        occupied_thresh: {type: number, minimum: 0, maximum: 1}
        free_thresh: {type: number, minimum: 0, maximum: 1}
        mode: {type: string, enum: [trinary, scale, raw]}
    FloorPlanResult:
      type: object
      required: [revision, format, regions, vertices, area_m2, bounds]
      additionalProperties: false
      properties:
        revision: {type: integer, minimum: 0}
        format: {type: string, enum: [polygon, raster]}
        regions: {type: integer, minimum: 0}
        vertices: {type: integer, minimum: 0}
        area_m2: {type: number, minimum: 0}
        bounds: {$ref: '#/components/schemas/Bounds'}

    # ---- maps ----
    PolygonFeature:
      type: object
      required: [type, geometry, properties]
      additionalProperties: false
      properties:
        type: {const: Feature}
        geometry:
          type: object
          required: [type, coordinates]
          additionalProperties: false
          properties:
            type: {const: MultiPolygon}
            coordinates:
              type: array
              description: Polygons of closed rings; outer counter-clockwise, holes clockwise.
              items:
                type: array
                items:
                  type: array
                  minItems: 4
                  items: {$ref: '#/components/schemas/Point'}
        properties:
          type: object
          required: [revision, source, area_m2, vertices]
          additionalProperties: false
          properties:
            revision: {type: integer, minimum: 0}
            source: {type: string, enum: [none, floor_plan, scans]}
            area_m2: {type: number, minimum: 0}
            vertices: {type: integer, minimum: 0}
    OccupancyGrid:
      type: object
      description: >-
        nav_msgs/OccupancyGrid: `data` row-major from the lower-left cell, -1 unknown,
        else the occupancy probability in percent.
      required: [revision, info, data]
      additionalProperties: false
      properties:
        revision: {type: integer, minimum: 0}
        info:
          type: object
          required: [resolution, width, height, origin]
          additionalProperties: false
          properties:
            resolution: {type: number, exclusiveMinimum: 0}
            width: {type: integer, minimum: 0}
            height: {type: integer, minimum: 0}
            origin:
              type: object
              required: [position, orientation]
              additionalProperties: false
              properties:
                position:
                  type: object
                  required: [x, y, z]
                  additionalProperties: false
                  properties: {x: {type: number}, y: {type: number}, z: {type: number}}
                orientation:
                  type: object
                  required: [x, y, z, w]
                  additionalProperties: false
                  properties:
                    {x: {type: number}, y: {type: number}, z: {type: number}, w: {type: number}}
        data:
          type: array
          items: {type: integer, minimum: -1, maximum: 100}
    Trajectory:
      type: object
      required: [revision, length_m, poses, nodes]
      additionalProperties: false
      properties:
        revision: {type: integer, minimum: 0}
        length_m: {type: number, minimum: 0}
        poses:
          type: array
          items:
            type: object
            required: [seq, stamp, x, y, theta, match]
            additionalProperties: false
            properties:
              seq: {type: integer, minimum: 0}
              stamp: {type: number}
              x: {type: number}
              y: {type: number}
              theta: {type: number}
              match: {$ref: '#/components/schemas/MatchStatus'}
        nodes:
          type: array
          description: >-
            Points along the path every mapping.trajectory.node_spacing_m, at most one in each
            square of half that side: a route driven again adds none.
          items: {$ref: '#/components/schemas/Point'}
    Viewpoints:
      type: object
      required: [revision, source, viewpoints, training_samples, mesh, compute_ms]
      additionalProperties: false
      properties:
        revision: {type: integer, minimum: 0}
        source: {type: string, enum: [floor_plan, scans]}
        viewpoints:
          type: array
          description: Highest peak first.
          items:
            type: object
            required: [x, y, value]
            additionalProperties: false
            properties:
              x: {type: number}
              y: {type: number}
              value: {type: number, description: The normalised mesh value at the viewpoint.}
        training_samples: {type: integer, minimum: 0}
        mesh:
          type: object
          required: [width, height, bounds]
          additionalProperties: false
          properties:
            width: {type: integer, minimum: 0}
            height: {type: integer, minimum: 0}
            bounds: {$ref: '#/components/schemas/Bounds'}
        compute_ms: {type: number, minimum: 0, description: What computing this revision took.}
    MeshJson:
      type: object
      description: >-
        Row-major arrays from the lowest row (y = min.y); `width` columns spaced like
        numpy.linspace from min.x to max.x.
      required: [layer, revision, grid, mean, variance, inside]
      additionalProperties: false
      properties:
        layer: {type: string, enum: [visibility, informative, combined]}
        revision: {type: integer, minimum: 0}
        grid:
          type: object
          required: [width, height, min, max, cell_width_m, cell_height_m]
          additionalProperties: false
          properties:
            width: {type: integer, minimum: 0}
            height: {type: integer, minimum: 0}
            min: {$ref: '#/components/schemas/Point'}
            max: {$ref: '#/components/schemas/Point'}
            cell_width_m: {type: number, minimum: 0}
            cell_height_m: {type: number, minimum: 0}
        mean:
          type: array
          items: {type: ['number', 'null']}
        variance:
          description: null unless config.viewpoints.mesh.compute_variance.
          oneOf:
            - type: 'null'
            - {type: array, items: {type: ['number', 'null']}}
        inside:
          type: array
          description: 1 where the cell lies inside the (prepared) map.
          items: {type: integer, enum: [0, 1]}
    # ---- decisions ----
    PlanRequest:
      type: object
      additionalProperties: false
      properties:
        strategy: {$ref: '#/components/schemas/StrategyName'}
        pose: {$ref: '#/components/schemas/Pose'}
    PlannedGoal:
      type: object
      required: [id, position, requested, score, distance_m, arrival_radius_m, kind, clearance_m]
      additionalProperties: false
      properties:
        id:
          type: integer
          minimum: 1
          description: >-
            Stable across plans: a goal within `exploration.goals.id_match_radius_m` of one
            the last plan issued keeps its id.
        position: {$ref: '#/components/schemas/Point'}
        requested: {$ref: '#/components/schemas/Point'}
        score: {type: number}
        distance_m: {type: number, minimum: 0}
        arrival_radius_m:
          type: number
          minimum: 0
          description: >-
            How close the robot must come for the goal to count as reached: half SCEAM's
            memory radius for a viewpoint (standing there visits it), 0.3 m for a frontier.
        kind:
          type: string
          enum: [viewpoint, frontier]
          description: >-
            A viewpoint (SCEAM, iSCEAM) is a spot to stand and scan from; a frontier is a
            spot to look past the known map from (the frontier strategies, SCEAM's
            completion once no viewpoint is left, and the corners SCEAM clears on its way,
            exploration.completion.left_behind_radius_m).
        clearance_m:
          type: [number, 'null']
          minimum: 0
          description: >-
            null, or the squeeze (exploration.goals.paths.squeeze_radius_m): the goal is
            reachable only with this clearance, not the robot's radius. Such goals come
            after the others.
    Plan:
      type: object
      required: [plan_id, revision, strategy, pose, status, done, reason, goals, first_goal, path,
                 path_length_m, candidates, remaining, dropped, order, search_radius_m,
                 clearance_m, meshes, compute_ms]
      additionalProperties: false
      properties:
        plan_id: {type: integer, minimum: 1}
        revision: {type: integer, minimum: 0}
        strategy: {$ref: '#/components/schemas/StrategyName'}
        pose: {$ref: '#/components/schemas/Pose'}
        status:
          type: string
          enum: [goals_ahead, explored, no_reachable_goal, robot_blocked]
          description: >-
            explored and no_reachable_goal come with done; robot_blocked means the pose is
            not on traversable space (turn in place, then plan again).
        done: {type: boolean}
        reason: {type: string}
        goals:
          type: array
          description: The reachable goals in visiting order.
          items: {$ref: '#/components/schemas/PlannedGoal'}
        first_goal: {type: [integer, 'null']}
        path:
          type: array
          description: The robot to the first goal, an A* polyline of planning-cell centres.
          items: {$ref: '#/components/schemas/Point'}
        path_length_m: {type: number, minimum: 0}
        candidates: {type: array, items: {$ref: '#/components/schemas/Point'}}
        remaining:
          type: array
          description: The candidates the strategy's memory keeps (not yet visited).
          items: {$ref: '#/components/schemas/Point'}
        dropped:
          type: array
          items:
            type: object
            required: [position, reason]
            additionalProperties: false
            properties:
              position: {$ref: '#/components/schemas/Point'}
              reason:
                type: string
                enum: [outside_region, blacklisted, no_traversable_cell, unreachable, duplicate]
        order:
          type: object
          required: [method, proven_optimal, iterations, length_m]
          additionalProperties: false
          properties:
            method: {type: string, enum: [trivial, held_karp, ant_colony]}
            proven_optimal: {type: boolean}
            iterations: {type: integer, minimum: 0}
            length_m: {type: number, minimum: 0}
        search_radius_m: {type: number, minimum: 0}
        clearance_m:
          type: [number, 'null']
          minimum: 0
          description: >-
            The first goal's clearance_m: null, or the clearance the path to it needs (no
            goal was reachable with the robot's radius).
        meshes:
          type: array
          description: The mesh layers this decision computed (GET .../mesh?layer=).
          items: {type: string, enum: [visibility, informative, combined]}
        compute_ms: {type: number, minimum: 0}
    GoalResultRequest:
      type: object
      required: [outcome]
      additionalProperties: false
      properties:
        outcome: {type: string, enum: [reached, failed, unreachable]}
        reason: {type: string, maxLength: 1000, description: Required unless reached.}
        position:
          $ref: '#/components/schemas/Point'
          description: Where the goal was; needed only for a goal the last plan did not issue.
    GoalResult:
      type: object
      required: [goal_id, outcome, known, revision, failed_goals, reached_goals]
      additionalProperties: false
      properties:
        goal_id: {type: integer, minimum: 0}
        outcome: {type: string, enum: [reached, failed, unreachable]}
        known: {type: boolean, description: The last plan issued this goal id.}
        revision: {type: integer, minimum: 0}
        failed_goals: {type: integer, minimum: 0, description: The blacklist's size.}
        reached_goals: {type: integer, minimum: 0}
    UnvisitedViewpoints:
      type: object
      required: [revision, strategy, viewpoints, candidates, search_radius_m, done, status, plan_id]
      additionalProperties: false
      properties:
        revision: {type: integer, minimum: 0}
        strategy: {$ref: '#/components/schemas/StrategyName'}
        viewpoints:
          type: array
          description: The candidates the strategy has not visited yet.
          items:
            type: object
            required: [x, y]
            additionalProperties: false
            properties:
              x: {type: number}
              y: {type: number}
        candidates: {type: array, items: {$ref: '#/components/schemas/Point'}}
        search_radius_m: {type: number, minimum: 0}
        done: {type: boolean}
        status: {type: string, enum: [goals_ahead, explored, no_reachable_goal, robot_blocked]}
        plan_id:
          type: [integer, 'null']
          description: The plan this set was taken from; null when computed afresh.
    Health:
      type: object
      required: [status, sessions, uptime_s]
      additionalProperties: false
      properties:
        status: {const: ok}
        sessions: {type: integer, minimum: 0}
        uptime_s: {type: number, minimum: 0}

paths:
  /v1/sessions:
    post:
      tags: [sessions]
      operationId: createSession
      summary: Create a session (an empty body takes every default).
      security: [{bearer: []}]
      requestBody:
        required: false
        content:
          application/json: {schema: {$ref: '#/components/schemas/CreateSession'}}
      responses:
        '201':
          description: Created.
          headers:
            Location: {schema: {type: string}}
          content:
            application/json: {schema: {$ref: '#/components/schemas/SessionDetail'}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '409': {$ref: '#/components/responses/Conflict'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '503': {$ref: '#/components/responses/Unavailable'}
    get:
      tags: [sessions]
      operationId: listSessions
      responses:
        '200':
          description: Every session's summary.
          content:
            application/json: {schema: {$ref: '#/components/schemas/SessionList'}}
        '401': {$ref: '#/components/responses/Unauthorized'}
  /v1/sessions/import:
    post:
      tags: [sessions]
      operationId: importSession
      summary: A new session from an export (GET .../export), replayed line by line.
      description: >-
        Each line goes through the same code as the live routes (scans in batches), so the
        new session reaches the export's revision with the same maps and strategy memory,
        and makes the same next plan. A bad line is refused naming it (`lines[7].ranges`)
        and leaves no session behind; the "end" line's revision must be reached.
      security: [{bearer: []}]
      requestBody:
        required: true
        content:
          application/x-ndjson: {schema: {type: string}}
          application/jsonl: {schema: {type: string}}
      responses:
        '201':
          description: Imported.
          headers:
            Location: {schema: {type: string}}
          content:
            application/json: {schema: {$ref: '#/components/schemas/SessionDetail'}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/sessions/{id}:
    parameters: [{$ref: '#/components/parameters/SessionId'}]
    get:
      tags: [sessions]
      operationId: getSession
      responses:
        '200':
          description: The session's state and complete config.
          content:
            application/json: {schema: {$ref: '#/components/schemas/SessionDetail'}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
    delete:
      tags: [sessions]
      operationId: deleteSession
      security: [{bearer: []}]
      responses:
        '204': {description: Deleted, with its journal.}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/sessions/{id}/scans:
    parameters: [{$ref: '#/components/parameters/SessionId'}]
    post:
      tags: [sessions]
      operationId: addScans
      summary: Add one scan or a batch; answers the corrected poses.
      description: >-
        The batch is applied in order and whole: any invalid scan rejects the request and
        leaves the session as it was. The 2xx comes after the scans are committed.
      security: [{bearer: []}]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              oneOf:
                - $ref: '#/components/schemas/Scan'
                - $ref: '#/components/schemas/ScanBatch'
      responses:
        '200':
          description: The scans' acknowledgements in request order.
          content:
            application/json: {schema: {$ref: '#/components/schemas/ScanBatchResult'}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/sessions/{id}/floorplan:
    parameters: [{$ref: '#/components/parameters/SessionId'}]
    put:
      tags: [sessions]
      operationId: putFloorPlan
      summary: Replace the polygon map with a floor plan.
      description: >-
        Vector plans (outer/holes, GeoJSON, HouseExpo) and raster maps (ROS map_server
        PGM or PNG with its YAML, as multipart or as JSON). A raster map becomes the
        free region holding the origin (else the largest), its obstacles as holes.
      security: [{bearer: []}]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              oneOf:
                - $ref: '#/components/schemas/RasterFloorPlan'
                - $ref: '#/components/schemas/PolygonFloorPlan'
          application/geo+json:
            schema: {$ref: '#/components/schemas/PolygonFloorPlan'}
          multipart/form-data:
            schema:
              type: object
              required: [image, yaml]
              properties:
                image: {type: string, contentMediaType: application/octet-stream}
                yaml: {type: string, description: The map_server YAML.}
      responses:
        '200':
          description: The plan as stored.
          content:
            application/json: {schema: {$ref: '#/components/schemas/FloorPlanResult'}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/sessions/{id}/plan:
    parameters: [{$ref: '#/components/parameters/SessionId'}]
    post:
      tags: [decisions]
      operationId: plan
      summary: The next decision; its goals keep their ids across replans.
      description: >-
        Runs the session's strategy (or the request's) from the request's pose (or the
        last corrected one) on the current maps: candidates, the ones its memory keeps,
        the reachable ones in visiting order, the path to the first, and `done` when
        nothing is left. The strategy's memory (search radius, issued goal ids) is
        committed with the plan. A floor plan without scans is planned on its raster.
      security: [{bearer: []}]
      requestBody:
        required: false
        content:
          application/json: {schema: {$ref: '#/components/schemas/PlanRequest'}}
      responses:
        '200':
          description: The plan.
          content:
            application/json: {schema: {$ref: '#/components/schemas/Plan'}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/sessions/{id}/goals/{goal_id}/result:
    parameters:
      - $ref: '#/components/parameters/SessionId'
      - name: goal_id
        in: path
        required: true
        schema: {type: string, pattern: '^[0-9]{1,19}$'}
    post:
      tags: [decisions]
      operationId: reportGoal
      summary: A goal reached or failed, for the strategy's memory and blacklist.
      description: >-
        Reached goals count as visited (SCEAM's memory); failed and unreachable ones are
        blacklisted (no goal is planned within `exploration.goals.blacklist_radius_m`).
        Durable like the scans. 404 for a goal id the last plan did not issue unless the
        body gives its position.
      security: [{bearer: []}]
      requestBody:
        required: true
        content:
          application/json: {schema: {$ref: '#/components/schemas/GoalResultRequest'}}
      responses:
        '200':
          description: Recorded.
          content:
            application/json: {schema: {$ref: '#/components/schemas/GoalResult'}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/sessions/{id}/events:
    parameters: [{$ref: '#/components/parameters/SessionId'}]
    get:
      tags: [decisions]
      operationId: events
      summary: Server-sent events of the session.
      description: >-
        `hello` first ({session, revision, last_event_id}: the stream is subscribed), then
        in the order they happen: `revision` ({revision, cause: scans|floor_plan,
        scan_count, map_source}), `plan` ({plan_id, revision, strategy, status, done,
        goals, first_goal}), `goal` ({goal_id, outcome, reason, known}), `done` (after the
        plan that says so: {plan_id, revision, status, reason}) and `closed` when the
        session is deleted. Events carry ids; Last-Event-ID (or ?after=) resumes after one
        (the last 512 are kept). An idle stream gets a comment line every
        `--stream-heartbeat-s`. Each open stream holds a worker: at most `--max-streams`
        are open, beyond that 503 with Retry-After.
      parameters:
        - {name: Last-Event-ID, in: header, schema: {type: string, pattern: '^[0-9]+$'}}
        - {name: after, in: query, schema: {type: string, pattern: '^[0-9]+$'}}
      responses:
        '200':
          description: text/event-stream, open until the client leaves.
          content:
            text/event-stream: {schema: {type: string}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '503': {$ref: '#/components/responses/StreamsFull'}
  /v1/sessions/{id}/export:
    parameters: [{$ref: '#/components/parameters/SessionId'}]
    get:
      tags: [sessions]
      operationId: exportSession
      summary: The session as JSON lines, to attach to a bug report or replay elsewhere.
      description: >-
        One JSON object per line: {"type": "session", "format": "sceam-session",
        "version": 1, id, name, created_at, config}, then every change in the order it was
        made: "floor_plan" {format, geometry}, "scan" (the scan's own fields), "plan"
        {plan_id, revision, request{strategy, pose}, goals, state}, "goal_result"
        {goal_id, outcome, reason, position, state} (state: the strategy's memory after
        it), and last {"type": "end", "revision"}. POST it to /v1/sessions/import.
      responses:
        '200':
          description: The lines.
          headers:
            Content-Disposition: {schema: {type: string}}
          content:
            application/x-ndjson: {schema: {type: string}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
  /v1/sessions/{id}/polygon:
    parameters: [{$ref: '#/components/parameters/SessionId'}]
    get:
      tags: [maps]
      operationId: getPolygon
      summary: The polygon map (the floor plan, or the scans' map brought up to date).
      responses:
        '200':
          description: A GeoJSON Feature (empty MultiPolygon before any map).
          content:
            application/geo+json: {schema: {$ref: '#/components/schemas/PolygonFeature'}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
  /v1/sessions/{id}/occupancy:
    parameters:
      - $ref: '#/components/parameters/SessionId'
      - name: format
        in: query
        schema: {type: string, enum: [json, pgm, png, zip], default: json}
        description: >-
          json: nav_msgs/OccupancyGrid; pgm and png: the map_server image (0 occupied,
          254 free, 205 unknown; row 0 at the top) with the YAML's values in X-Map-*
          headers; zip: map.pgm and map.yaml.
    get:
      tags: [maps]
      operationId: getOccupancy
      responses:
        '200':
          description: The occupancy grid.
          headers:
            X-Revision: {$ref: '#/components/headers/Revision'}
            X-Map-Resolution: {schema: {type: string}}
            X-Map-Origin: {schema: {type: string}, description: 'x,y,yaw of the lower-left cell corner'}
          content:
            application/json: {schema: {$ref: '#/components/schemas/OccupancyGrid'}}
            image/x-portable-graymap: {schema: {type: string, contentMediaType: image/x-portable-graymap}}
            image/png: {schema: {type: string, contentMediaType: image/png}}
            application/zip: {schema: {type: string, contentMediaType: application/zip}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
  /v1/sessions/{id}/trajectory:
    parameters: [{$ref: '#/components/parameters/SessionId'}]
    get:
      tags: [maps]
      operationId: getTrajectory
      responses:
        '200':
          description: >-
            The corrected poses (every scan's, read from the journal) and the trajectory
            nodes.
          content:
            application/json: {schema: {$ref: '#/components/schemas/Trajectory'}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
  /v1/sessions/{id}/viewpoints:
    parameters: [{$ref: '#/components/parameters/SessionId'}]
    get:
      tags: [maps]
      operationId: getViewpoints
      summary: Viewpoints of the visibility mesh of the current revision (cached).
      description: >-
        With `strategy` (empty: the session's), the strategy's unvisited set instead: the
        candidates its memory keeps, from the last plan when nothing changed since, else
        from a decision on a copy of the memory (which stays as it was).
      parameters:
        - {name: If-None-Match, in: header, schema: {type: string}}
        - name: strategy
          in: query
          schema: {type: string, enum: ['', sceam, isceam, nearest_frontier, information_greedy, hybrid25, hybrid50, hybrid75]}
      responses:
        '200':
          description: The viewpoints.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            application/json:
              schema:
                oneOf:
                  - $ref: '#/components/schemas/Viewpoints'
                  - $ref: '#/components/schemas/UnvisitedViewpoints'
        '304': {$ref: '#/components/responses/NotModified'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
  /v1/sessions/{id}/mesh:
    parameters:
      - $ref: '#/components/parameters/SessionId'
      - name: layer
        in: query
        schema: {type: string, enum: [visibility, informative, combined], default: visibility}
        description: >-
          visibility: the GP of wall distance; informative: iSCEAM's GP over the grid's
          uncertain cells (409 without scans or without uncertain cells); combined:
          normalise(visibility + weight x informative) thresholded at zeta.
      - name: format
        in: query
        schema: {type: string, enum: [json, bin, ply], default: json}
        description: >-
          json: MeshJson; bin: little-endian float32 arrays back to back (named in
          X-Mesh-Arrays: mean, variance when computed, inside as 0/1), the grid in
          X-Mesh-Width, -Height, -Min-X, -Min-Y, -Max-X, -Max-Y; ply: binary PLY height
          field (z = mean) for 3D viewers.
    get:
      tags: [maps]
      operationId: getMesh
      parameters:
        - {name: If-None-Match, in: header, schema: {type: string}}
      responses:
        '200':
          description: The layer's mesh of the current revision.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
            X-Revision: {$ref: '#/components/headers/Revision'}
          content:
            application/json: {schema: {$ref: '#/components/schemas/MeshJson'}}
            application/octet-stream: {schema: {type: string, contentMediaType: application/octet-stream}}
            application/x-ply: {schema: {type: string, contentMediaType: application/x-ply}}
        '304': {$ref: '#/components/responses/NotModified'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
  /v1/sessions/{id}/render/mesh.png:
    parameters:
      - $ref: '#/components/parameters/SessionId'
      - name: layer
        in: query
        schema: {type: string, enum: [visibility, informative, combined], default: visibility}
        description: As for /mesh (informative is a 409 without scans or uncertain cells).
      - {name: width, in: query, schema: {type: integer, minimum: 16, maximum: 4096, default: 800}}
      - {name: height, in: query, schema: {type: integer, minimum: 16, maximum: 4096, default: 600}}
      - name: azimuth
        in: query
        schema: {type: number, minimum: -360, maximum: 360, default: -60}
        description: >-
          Degrees, where the camera stands, counter-clockwise from the map's +x axis.
      - name: elevation
        in: query
        schema: {type: number, minimum: 0, maximum: 90, default: 35}
        description: >-
          Degrees above the horizon; 90 looks straight down (north up at azimuth -90).
    get:
      tags: [renders]
      operationId: renderMesh
      summary: The layer's mesh as a lit, viridis-coloured height field (PNG).
      description: >-
        Cells inside the polygon the GP was trained on, the mean normalised over them as
        height and colour; that polygon's outline and the viewpoints as markers. Rendered
        offscreen, cached per revision and parameters; the ETag names both.
      parameters:
        - {name: If-None-Match, in: header, schema: {type: string}}
      responses:
        '200':
          description: The picture of the current revision.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
            X-Revision: {$ref: '#/components/headers/Revision'}
          content:
            image/png: {schema: {type: string, contentMediaType: image/png}}
        '304': {$ref: '#/components/responses/NotModified'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
        '422': {$ref: '#/components/responses/Unprocessable'}
  /v1/sessions/{id}/render/map.png:
    parameters:
      - $ref: '#/components/parameters/SessionId'
      - {name: width, in: query, schema: {type: integer, minimum: 16, maximum: 4096, default: 800}}
      - {name: height, in: query, schema: {type: integer, minimum: 16, maximum: 4096, default: 800}}
    get:
      tags: [renders]
      operationId: renderMap
      summary: The session's map from above, north up (PNG).
      description: >-
        The occupancy grid in grey (map_server's: white free, black occupied, 205
        unknown), the polygon map's outline, the trajectory and its nodes, the viewpoints,
        the goals of the session's last plan in the order it issued them (numbered, with
        arrows; none before the first plan since sceamd started, as the journal keeps goal
        ids, not positions), the robot and a scale bar in metres. Cached per revision, last
        plan and size; the ETag names all three.
      parameters:
        - {name: If-None-Match, in: header, schema: {type: string}}
      responses:
        '200':
          description: The picture of the current revision.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
            X-Revision: {$ref: '#/components/headers/Revision'}
          content:
            image/png: {schema: {type: string, contentMediaType: image/png}}
        '304': {$ref: '#/components/responses/NotModified'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '422': {$ref: '#/components/responses/Unprocessable'}
  /healthz:
    get:
      tags: [system]
      operationId: health
      responses:
        '200':
          description: Alive.
          content:
            application/json: {schema: {$ref: '#/components/schemas/Health'}}
  /metrics:
    get:
      tags: [system]
      operationId: metrics
      responses:
        '200':
          description: >-
            Prometheus text: sceam_http_requests_total and
            sceam_http_request_duration_seconds per route, sceam_pipeline_stage_seconds,
            sceam_scans_ingested_total, sceam_sessions, sceam_replay_mismatches_total.
          content:
            text/plain: {schema: {type: string}}
  /v1/openapi.yaml:
    get:
      tags: [system]
      operationId: openapi
      responses:
        '200':
          description: This document.
          content:
            application/yaml: {schema: {type: string}}
  /:
    get:
      tags: [system]
      operationId: webPage
      responses:
        '200':
          description: The web page (web_static/).
          content:
            text/html: {schema: {type: string}}
