"""rmw_zenoh (Jazzy) wire format: key expressions, type hash, attachment, tokens, and what a
plain zenoh subscriber (not our runtime) receives from one of our publishers."""
import struct
import threading
import time

import pytest
import zenoh
import zenoh.ext as zx

from rclpy_compat import msg, wire
from rclpy_compat.qos import QoSProfile, qos_profile_sensor_data
from rclpy_compat.router import free_port

STRING_HASH = 'RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18'


def test_dds_type_name_and_rihs01_hash_of_string():
    """std_msgs/msg/String is std_msgs::msg::dds_::String_ with rmw_zenoh design.md's hash."""
    assert wire.dds_type_name('std_msgs/msg/String') == 'std_msgs::msg::dds_::String_'
    assert wire.ros_type_name('std_msgs::msg::dds_::String_') == 'std_msgs/msg/String'
    assert wire.type_hash('std_msgs/msg/String') == STRING_HASH


def test_topic_key_expressions_of_the_design_doc():
    """<domain>/<topic without outer slashes>/<dds type>/<hash>, as in the design examples."""
    assert wire.topic_keyexpr(0, '/chatter', 'std_msgs/msg/String') == \
        '0/chatter/std_msgs::msg::dds_::String_/' + STRING_HASH
    assert wire.topic_keyexpr(0, '/robot1/chatter', 'std_msgs/msg/String') == \
        '0/robot1/chatter/std_msgs::msg::dds_::String_/' + STRING_HASH
    assert wire.topic_keyexpr(2, '/robot1/chatter/', 'std_msgs/msg/String').startswith(
        '2/robot1/chatter/std_msgs')


def test_attachment_is_33_bytes_and_matches_zenoh_ext_serializer():
    """seq int64 LE + timestamp int64 LE + 0x10 + 16-byte GID, identical to what
    zenoh-ext's serializer (which rmw_zenoh's AttachmentData uses) makes of the tuple."""
    gid = bytes(range(16))
    stamp = 0x0102030405060708
    data = wire.pack_attachment(1, stamp, gid)
    assert len(data) == 33
    assert data == struct.pack('<qqB', 1, stamp, 16) + gid
    assert data.hex() == '0100000000000000' + '0807060504030201' + '10' + gid.hex()
    theirs = zx.z_serialize((zx.Int64(1), zx.Int64(stamp),
                             [zx.UInt8(b) for b in gid])).to_bytes()
    assert data == theirs
    assert wire.unpack_attachment(data) == (1, stamp, gid)
    with pytest.raises(ValueError):
        wire.unpack_attachment(data[:-1])
    with pytest.raises(ValueError):
        wire.unpack_attachment(data[:16] + b'\x18' + data[17:])


def test_qos_and_liveliness_tokens():
    """Token QoS leaves rmw_zenoh's defaults empty; tokens mangle '/' to '%'."""
    assert wire.qos_to_keyexpr(QoSProfile(depth=42)) == '::,:,:,:,,'
    assert wire.qos_to_keyexpr(QoSProfile(depth=10)) == '::,10:,:,:,,'
    assert wire.qos_to_keyexpr(qos_profile_sensor_data) == '2::,5:,:,:,,'
    node = wire.liveliness_keyexpr(0, 'abc', 3, 3, 'node', '/', 'talker')
    assert node == '@ros2_lv/0/abc/3/3/NN/%/%/talker'
    pub = wire.liveliness_keyexpr(5, 'abc', 3, 4, 'publisher', '/ns', 'talker',
                                  topic='/ns/chatter', typename='std_msgs/msg/String',
                                  qos=QoSProfile(depth=10))
    assert pub == ('@ros2_lv/5/abc/3/4/MP/%/%ns/talker/%ns%chatter/'
                   'std_msgs::msg::dds_::String_/' + STRING_HASH + '/::,10:,:,:,,')
    info = wire.parse_liveliness_keyexpr(pub)
    assert info['entity'] == 'publisher' and info['topic'] == '/ns/chatter'
    assert info['typename'] == 'std_msgs/msg/String' and info['namespace'] == '/ns'


def test_a_plain_zenoh_subscriber_receives_rmw_zenoh_samples(make_context, monkeypatch):
    """Over a zenoh router on loopback, a raw zenoh-python subscriber on the expected key
    gets the CDR bytes of rosbags' serialize_cdr and a 33-byte attachment with sequence
    numbers 1, 2; a liveliness query finds the node and publisher tokens. The other way, our
    subscription takes a raw zenoh put with an attachment and drops one without (rmw_zenoh's
    rule)."""
    from rclpy_compat.context import Context
    from rclpy_compat.interfaces.std_msgs.msg import String
    from rclpy_compat.node import Node
    from rclpy_compat.router import start_router
    domain = 40 + free_port() % 100
    with start_router() as router:
        monkeypatch.setenv('RMW_IMPLEMENTATION', 'rmw_zenoh_cpp')
        monkeypatch.setenv('ZENOH_CONFIG_OVERRIDE', f'connect/endpoints=["{router.endpoint}"]')
        config = zenoh.Config()
        config.insert_json5('mode', '"peer"')
        config.insert_json5('connect/endpoints', f'["{router.endpoint}"]')
        config.insert_json5('listen/endpoints', '["tcp/127.0.0.1:0"]')
        config.insert_json5('scouting/multicast/enabled', 'false')
        spy = zenoh.open(config)
        got, event = [], threading.Event()

        def on_sample(sample):
            if len(got) == 2:  # later samples are the spy's own puts
                return
            attachment = sample.attachment
            got.append((str(sample.key_expr), sample.payload.to_bytes(),
                        attachment.to_bytes() if attachment is not None else b''))
            if len(got) == 2:
                event.set()

        key = wire.topic_keyexpr(domain, '/robot1/chatter', 'std_msgs/msg/String')
        sub = spy.declare_subscriber(key, on_sample)
        context = Context()
        context.init(['test'], domain_id=domain)
        try:
            node = Node('talker', namespace='robot1', context=context)
            pub = node.create_publisher(String, 'chatter', 10)
            heard = []
            node.create_subscription(String, 'chatter', lambda m: heard.append(m.data), 10)
            for _ in range(100):  # until the subscriber is matched
                if spy.liveliness().get(f'@ros2_lv/{domain}/**/MP/**', timeout=1.0):
                    break
            time.sleep(0.3)
            pub.publish(String(data='hello world'))
            pub.publish(String(data='again'))
            assert event.wait(10), got
            tokens: list[str] = []
            for _ in range(10):  # a loaded machine (tests in parallel) may answer a query late: ask again
                tokens = [str(r.ok.key_expr) for r in spy.liveliness().get(
                    f'@ros2_lv/{domain}/**', timeout=2.0) if r.ok]
                if any('/NN/%/%robot1/talker' in t for t in tokens):
                    break
            from rclpy_compat.executors import SingleThreadedExecutor
            executor = SingleThreadedExecutor(context=context)
            executor.add_node(node)
            for _ in range(20):
                executor.spin_once(timeout_sec=0.05)
            assert heard == ['hello world', 'again']  # our own, through the session
            spy.put(key, msg.serialize(String(data='no attachment')))
            spy.put(key, msg.serialize(String(data='raw zenoh')),
                    attachment=wire.pack_attachment(1, time.time_ns(), bytes(16)))
            end = time.monotonic() + 10
            while len(heard) < 3 and time.monotonic() < end:
                executor.spin_once(timeout_sec=0.05)
            time.sleep(0.2)
            executor.spin_once(timeout_sec=0.05)
        finally:
            context.shutdown()
            sub.undeclare()
            spy.close()
    assert [k for k, _, _ in got] == [key, key]
    assert heard == ['hello world', 'again', 'raw zenoh']
    assert got[0][1] == msg.serialize(String(data='hello world'))
    assert got[0][1] == b'\x00\x01\x00\x00\x0c\x00\x00\x00hello world\x00'
    seqs = [wire.unpack_attachment(a)[0] for _, _, a in got]
    assert seqs == [1, 2] and all(len(a) == 33 for _, _, a in got)
    assert any(t.startswith(f'@ros2_lv/{domain}/') and '/NN/%/%robot1/talker' in t
               for t in tokens), tokens
    assert any('/MP/%/%robot1/talker/%robot1%chatter/std_msgs::msg::dds_::String_/' in t
               for t in tokens), tokens


def test_gid_is_xxh3_128_of_the_token_key_low_then_high_little_endian():
    """rmw_zenoh liveliness_utils.cpp: XXH3-128 of the liveliness key, low64 then high64 (LE)."""
    gid = wire.entity_gid('@ros2_lv/0/abc/3/3/NN/%/%/talker')
    assert gid.hex() == '5b896e155b821ad3d7654b32eb8f9840'
    assert len(wire.entity_gid('x')) == wire.GID_SIZE


def test_best_available_keeps_code_4_in_tokens_and_is_neither_reliable_nor_transient_local():
    """rmw_zenoh's best_available_qos resolves only SYSTEM_DEFAULT/UNKNOWN: BEST_AVAILABLE stays 4
    (5 for liveliness) in the token, and the publisher treats it as best effort, volatile."""
    from rclpy_compat.qos import DurabilityPolicy, ReliabilityPolicy, qos_profile_best_available
    _, depth, reliability, durability = wire.adapted_qos(qos_profile_best_available)
    assert (depth, reliability, durability) == (10, ReliabilityPolicy.BEST_AVAILABLE,
                                                DurabilityPolicy.BEST_AVAILABLE)
    assert wire.qos_to_keyexpr(qos_profile_best_available) == '4:4:,10:,:,:5,,'
