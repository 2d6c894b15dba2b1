# The RATTLE workspace on Debian 12 (bookworm), built by the same set-up script as `make demo`/`make test`.
#   docker build -f docker/Dockerfile -t rattle .
#   docker run --rm rattle make demo          # headless ISS scenario; results in /rattle/results/demo
#   docker run --rm rattle make test
FROM debian:bookworm
ENV DEBIAN_FRONTEND=noninteractive LANG=C.UTF-8
RUN apt-get update && apt-get install -y --no-install-recommends make sudo ca-certificates \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /rattle
COPY . /rattle
RUN rm -rf build devel logs results && sh scripts/setup.sh && make build
CMD ["make", "demo"]
