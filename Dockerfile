# sceamd and sceam-sim on Debian 12. Both stages install their packages through the
# project's one list, scripts/install-deps.sh (build mode, then runtime mode).
FROM debian:12 AS build
WORKDIR /src
COPY scripts/install-deps.sh scripts/install-deps.sh
RUN bash scripts/install-deps.sh --build
COPY . .
RUN cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
 && cmake --build build --target sceamd sceam-sim

FROM debian:12 AS runtime
COPY scripts/install-deps.sh /tmp/install-deps.sh
RUN bash /tmp/install-deps.sh --runtime && rm -rf /var/lib/apt/lists/* /tmp/install-deps.sh \
 && useradd --system --create-home --home-dir /var/lib/sceam --shell /usr/sbin/nologin sceam \
 && mkdir -p /var/lib/sceam/data && chown sceam:sceam /var/lib/sceam/data
COPY --from=build /src/build/bin/sceamd /src/build/bin/sceam-sim /usr/local/bin/
# The binaries look for it in $ORIGIN/../lib.
COPY --from=build /src/build/lib/libsceam_icp.so /usr/local/lib/
COPY --from=build /src/web_static /usr/local/share/sceam/web_static
COPY --from=build /src/examples /usr/local/share/sceam/examples
USER sceam
WORKDIR /var/lib/sceam
VOLUME /var/lib/sceam/data
EXPOSE 8080
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s --retries=3 \
  CMD curl -fsS http://127.0.0.1:8080/healthz || exit 1
ENTRYPOINT ["sceamd", "--bind", "0.0.0.0", "--port", "8080", "--data-dir", "/var/lib/sceam/data", \
            "--web-root", "/usr/local/share/sceam/web_static"]
