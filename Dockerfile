# lemmm-server in a container, built from source on Debian 12 with the project's own scripts:
#   docker build -t lemmm . && docker run --rm -p 8080:8080 lemmm
# It runs what the README's serve command runs (scripts/serve.sh): the Release lemmm-server built by
# scripts/build-server.sh, with no arguments, i.e. every default (port 8080, all addresses, one worker per
# CPU, the bundled model). LEMMM_* variables configure it the same way in both (docs/api.md). On
# `docker stop` it drains (SIGTERM): give it the drain time, e.g. `docker stop -t 35`.
FROM debian:12 AS build
WORKDIR /src
COPY scripts/install-deps.sh scripts/install-deps.sh
RUN bash scripts/install-deps.sh --server && rm -rf /var/lib/apt/lists/*
COPY . .
RUN bash scripts/build-server.sh -DLEMMM_BUILD_TESTS=OFF -DLEMMM_BUILD_BENCH=OFF -DLEMMM_DATA_DIR=/opt/lemmm/data \
 && strip build/release/server/lemmm-server

FROM debian:12-slim
COPY scripts/install-deps.sh /tmp/install-deps.sh
RUN bash /tmp/install-deps.sh --runtime && rm -rf /var/lib/apt/lists/* /tmp/install-deps.sh \
 && useradd --system --uid 10001 --no-create-home --shell /usr/sbin/nologin lemmm
COPY --from=build /src/build/release/server/lemmm-server /usr/local/bin/lemmm-server
COPY data/models /opt/lemmm/data/models
COPY data/trials /opt/lemmm/data/trials
USER 10001:10001
EXPOSE 8080
STOPSIGNAL SIGTERM
HEALTHCHECK --interval=30s --timeout=5s --start-period=5s --retries=3 CMD ["/usr/local/bin/lemmm-server", "--probe"]
ENTRYPOINT ["/usr/local/bin/lemmm-server"]
