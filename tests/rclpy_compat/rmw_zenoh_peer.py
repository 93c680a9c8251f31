"""An rmw_zenoh_cpp (Jazzy >= 0.2.4) stand-in on another zenoh: publisher, subscriber and graph checks.

Run with the interop test's second interpreter (eclipse-zenoh 1.6.2, the zenoh of rmw_zenoh 0.2.9), never
with the project's: it imports nothing of the project and is written from rmw_zenoh's documented behaviour
(docs/design.md, liveliness_utils.cpp, attachment_helpers.cpp, rmw_publisher_data.cpp,
rmw_subscription_data.cpp), not from rclpy_compat. One JSON object per line on stdout.

    python rmw_zenoh_peer.py ROLE --connect tcp/127.0.0.1:P --domain D --topic /t [--count N] [--latched]

Roles: ``listen`` (subscribe, print N samples with their attachment), ``talk`` (wait for a subscription
token on the topic, publish N), ``latch`` (publish N on a TRANSIENT_LOCAL publisher, then stay until stdin
closes). Every role first prints ``{"ready": ...}`` with its own token keys, and ends on its own timeout.
"""
from __future__ import annotations

import argparse
import json
import struct
import sys
import threading
import time

import zenoh
import zenoh.ext as zx

ADMIN = "@ros2_lv"
STRING = "std_msgs::msg::dds_::String_"
STRING_HASH = "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"  # design.md
ENTITIES = {"NN", "MP", "MS", "SS", "SC"}
# rmw/types.h codes rmw_zenoh's keyexpr_to_qos accepts (the 0.2.x maps)
RELIABILITY, DURABILITY, HISTORY, LIVELINESS = {"0", "1", "2", "3", "4"}, {"0", "1", "2", "3", "4"}, \
    {"0", "1", "2", "3"}, {"0", "1", "3", "4", "5"}
NODE = "rmw_peer"


def out(**obj) -> None:
    print(json.dumps(obj), flush=True)


def mangle(name: str) -> str:
    return name.replace("/", "%")


def check_qos(text: str) -> str | None:
    """What keyexpr_to_qos would refuse in a token's QoS part, or None."""
    parts = text.split(":")
    if len(parts) < 6:
        return "fewer than 6 QoS fields"
    comps = [p.split(",") for p in parts[2:6]]
    if [len(c) >= n for c, n in zip(comps, (2, 2, 2, 3))] != [True] * 4:
        return "a QoS field has too few components"
    for value, allowed in ((parts[0], RELIABILITY), (parts[1], DURABILITY), (comps[0][0], HISTORY),
                           (comps[3][0], LIVELINESS)):
        if value and value not in allowed:
            return f"unknown policy code {value}"
    for value in comps[0][1:2] + comps[1][:2] + comps[2][:2] + comps[3][1:3]:
        if value and not value.isdigit():
            return f"not a number: {value}"
    return None


def parse_token(key: str) -> dict:
    """rmw_zenoh's Entity from a liveliness key (its parsing rules), or {'error': why}."""
    parts = key.split("/")
    if len(parts) < 9:
        return {"error": f"{len(parts)} parts, at least 9 needed"}
    if any(not p for p in parts):
        return {"error": "empty part"}
    if parts[0] != ADMIN:
        return {"error": "admin space"}
    if parts[5] not in ENTITIES:
        return {"error": f"entity {parts[5]}"}
    if not parts[1].isdigit():
        return {"error": "domain id"}
    entity = {"key": key, "domain": int(parts[1]), "zid": parts[2], "nid": parts[3], "id": parts[4],
              "kind": parts[5], "enclave": parts[6].replace("%", "/"), "namespace": parts[7].replace("%", "/"),
              "node": parts[8].replace("%", "/")}
    if parts[5] != "NN":
        if len(parts) < 13:
            return {"error": "endpoint token without topic, type, hash and QoS"}
        why = check_qos(parts[12])
        if why:
            return {"error": why}
        entity.update(topic=parts[9].replace("%", "/"), type=parts[10], hash=parts[11], qos=parts[12])
    return entity


def topic_key(domain: int, topic: str) -> str:
    return f"{domain}/{topic.strip('/')}/{STRING}/{STRING_HASH}"


def cdr_string(text: str) -> bytes:
    data = text.encode() + b"\0"
    return b"\x00\x01\x00\x00" + struct.pack("<I", len(data)) + data


def read_cdr_string(payload: bytes) -> str:
    if payload[:4] != b"\x00\x01\x00\x00":
        raise ValueError(f"encapsulation {payload[:4].hex()}")
    (n,) = struct.unpack_from("<I", payload, 4)
    return payload[8:8 + n - 1].decode()


def attachment(seq: int, gid: bytes) -> bytes:
    """AttachmentData::serialize_to_zbytes: int64 sequence, int64 source timestamp, 16 GID bytes."""
    return zx.z_serialize((zx.Int64(seq), zx.Int64(time.time_ns()), [zx.UInt8(b) for b in gid])).to_bytes()


def qos_part(latched: bool) -> str:
    return ":1:,10:,:,:,," if latched else "::,10:,:,:,,"  # durability 1; rmw_zenoh leaves defaults empty


def other_tokens(session, domain: int, zid: str, deadline: float) -> list[dict]:
    """The parsed liveliness tokens of the other sessions on the domain, queried again every 0.1 s until there is one
    (a loaded machine may answer the first query before the router has passed on the other sessions' tokens) or
    until the deadline (then none: the test reports it)."""
    while True:
        keys = [str(r.ok.key_expr) for r in session.liveliness().get(f"{ADMIN}/{domain}/**") if r.ok is not None]
        others = [parse_token(k) for k in keys if f"/{zid}/" not in k]
        if others or time.monotonic() >= deadline:
            return others
        time.sleep(0.1)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("role", choices=("listen", "talk", "latch"))
    ap.add_argument("--connect", required=True)
    ap.add_argument("--domain", type=int, required=True)
    ap.add_argument("--topic", required=True)
    ap.add_argument("--count", type=int, default=3)
    ap.add_argument("--latched", action="store_true", help="TRANSIENT_LOCAL (KEEP_LAST 10)")
    ap.add_argument("--timeout", type=float, default=20.0)
    args = ap.parse_args()
    args.latched = args.latched or args.role == "latch"

    config = zenoh.Config()
    for key, value in (("mode", '"peer"'), ("connect/endpoints", json.dumps([args.connect])),
                       ("listen/endpoints", '["tcp/127.0.0.1:0"]'), ("scouting/multicast/enabled", "false"),
                       ("timestamping/enabled", "true")):
        config.insert_json5(key, value)
    session = zenoh.open(config)
    zid = str(session.zid())
    base = f"{ADMIN}/{args.domain}/{zid}/0"
    node_token = session.liveliness().declare_token(f"{base}/0/NN/%/%/{NODE}")
    kind = "MS" if args.role == "listen" else "MP"
    endpoint = f"{base}/1/{kind}/%/%/{NODE}/{mangle(args.topic)}/{STRING}/{STRING_HASH}/{qos_part(args.latched)}"
    key = topic_key(args.domain, args.topic)
    deadline = time.monotonic() + args.timeout
    done = threading.Event()

    if args.role == "listen":
        got = []

        def on_sample(sample):
            try:
                seq, stamp, gid = zx.z_deserialize(tuple[zx.Int64, zx.Int64, list[zx.UInt8]], sample.attachment)
                out(sample=read_cdr_string(sample.payload.to_bytes()), key=str(sample.key_expr), seq=int(seq),
                    stamp=int(stamp), gid=bytes(int(b) for b in gid).hex(),
                    attachment_len=len(sample.attachment.to_bytes()))
            except Exception as exc:  # rmw_zenoh drops a sample it cannot read
                out(bad_sample=repr(exc))
            got.append(1)
            if len(got) >= args.count:
                done.set()

        options = {}
        if args.latched:  # rmw_subscription_data.cpp for TRANSIENT_LOCAL (RELIABLE)
            options = {"history": zx.HistoryConfig(detect_late_publishers=True, max_samples=10),
                       "recovery": zx.RecoveryConfig(heartbeat=True), "subscriber_detection": True}
        sub = zx.declare_advanced_subscriber(session, key, on_sample, **options)
        token = session.liveliness().declare_token(endpoint)
        graph = other_tokens(session, args.domain, zid, min(deadline, time.monotonic() + 10.0))
        out(ready=True, node_token=f"{base}/0/NN/%/%/{NODE}", token=endpoint, graph=graph)
        done.wait(max(0.0, deadline - time.monotonic()))
        sub.undeclare()
    else:
        options = {"reliability": zenoh.Reliability.RELIABLE, "congestion_control": zenoh.CongestionControl.DROP}
        if args.latched:  # rmw_publisher_data.cpp for TRANSIENT_LOCAL + RELIABLE
            options.update(cache=zx.CacheConfig(max_samples=10), publisher_detection=True,
                           sample_miss_detection=zx.MissDetectionConfig(sporadic_heartbeat=0.5))
        pub = zx.declare_advanced_publisher(session, key, **options)
        token = session.liveliness().declare_token(endpoint)
        gid = bytes(range(100, 116))  # rmw_zenoh hashes the token key; any 16 bytes travel the same way
        out(ready=True, token=endpoint, gid=gid.hex())
        if args.role == "talk":  # wait for a subscription token on the topic, as a matched-count check would
            matched = threading.Event()

            def on_token(sample):
                entity = parse_token(str(sample.key_expr))
                if entity.get("kind") == "MS" and entity.get("topic") == args.topic:
                    out(matched=entity)
                    matched.set()

            watcher = session.liveliness().declare_subscriber(f"{ADMIN}/{args.domain}/**", on_token, history=True)
            if not matched.wait(max(0.0, deadline - time.monotonic())):
                out(error="no subscription token for the topic")
                return 1
            watcher.undeclare()
            time.sleep(0.2)  # let the subscriber's interest reach this peer
        for seq in range(1, args.count + 1):
            pub.put(cdr_string(f"peer {seq}"), attachment=attachment(seq, gid))
        out(published=args.count)
        if args.role == "latch":
            threading.Thread(target=lambda: (sys.stdin.read(), done.set()), daemon=True).start()
            done.wait(max(0.0, deadline - time.monotonic()))
        else:
            time.sleep(0.3)
        pub.undeclare()
    token.undeclare()
    node_token.undeclare()
    session.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
