# lemmm-server in a container: built from source on Debian 12 with the project's own install script.
#   docker build -t lemmm . && docker run --rm -p 8080:8080 lemmm
FROM debian:12 AS build
WORKDIR /src
COPY scripts/install-deps.sh scripts/install-deps.sh
RUN bash scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake --preset release -DLEMMM_BUILD_TESTS=OFF -DLEMMM_BUILD_BENCH=OFF -DLEMMM_DATA_DIR=/opt/lemmm/data \
 && cmake --build --preset release --target lemmm-server -j "$(nproc)"

FROM debian:12
COPY scripts/install-deps.sh /tmp/install-deps.sh
RUN bash /tmp/install-deps.sh --runtime && rm -rf /var/lib/apt/lists/* /tmp/install-deps.sh
COPY --from=build /src/build/release/server/lemmm-server /usr/local/bin/lemmm-server
COPY data /opt/lemmm/data
RUN useradd --system --no-create-home lemmm
USER lemmm
EXPOSE 8080
ENV LEMMM_PORT=8080
HEALTHCHECK --interval=30s --timeout=3s CMD curl -fsS http://localhost:8080/healthz || exit 1
ENTRYPOINT ["/usr/local/bin/lemmm-server"]
