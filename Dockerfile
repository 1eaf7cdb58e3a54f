# uav-handover xApp image. Build: docker build -t uav-handover:0.1.0 .
# No system protoc is needed: build.rs compiles proto/ with protox. The shipped models are
# embedded in the binary, so the image needs no model volume.
FROM rust:1.95-slim-bookworm AS build
WORKDIR /src
COPY Cargo.toml Cargo.lock build.rs ./
COPY proto proto
COPY src src
COPY benches benches
COPY config config
COPY models models
# Without debug info and symbols (the release profile has no debug info since CI ran out of
# disk; `--profile profiling` keeps line tables): the red-team review measured 168 MB with
# them, 41 MB stripped; not re-measured here. The settings stay so that the image does not
# depend on the profile's.
ENV CARGO_PROFILE_RELEASE_DEBUG=false CARGO_PROFILE_RELEASE_STRIP=symbols
RUN cargo build --release --locked --bin uav-handover

FROM debian:bookworm-slim
RUN useradd --system --uid 10001 xapp
COPY --from=build /src/target/release/uav-handover /usr/local/bin/uav-handover
COPY config /etc/uav-handover/
USER 10001
# gRPC (health, reflection; the xApp is a client of E2T, it serves no E2), and HTTP (A1-EI,
# REST, health, metrics).
EXPOSE 50051 8080
ENV RUST_LOG=info
ENTRYPOINT ["/usr/local/bin/uav-handover"]
CMD ["serve", "--config", "/etc/uav-handover/xapp.toml"]
