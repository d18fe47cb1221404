# sceamd with its data volume on 127.0.0.1:8080, and `demo`: the simulator exploring the
# bundled nine-room house through it. `docker compose up`, then http://127.0.0.1:8080/.
# tests/deploy/check_deployment.py checks that every path, port and flag named here exists.
services:
  sceamd:
    build: .
    image: sceam:latest
    ports:
      - "127.0.0.1:8080:8080"
    volumes:
      - sceam-data:/var/lib/sceam/data
    restart: unless-stopped

  demo:
    image: sceam:latest
    depends_on:
      sceamd:
        condition: service_healthy
    entrypoint: ["sceam-sim"]
    command: ["run", "--server", "http://sceamd:8080",
              "--plan", "/usr/local/share/sceam/examples/plans/house_nine_rooms.json",
              "--strategy", "sceam", "--seed", "1"]
    restart: "no"

volumes:
  sceam-data:
