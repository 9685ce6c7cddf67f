"""The network rule every process that starts DDS applies first: DDS stays on this
machine unless the user opens it on purpose.

With nothing set, a process confines DDS itself before rclpy starts: it takes the
shipped Fast DDS profile, config/dds/loopback_only.xml (shared memory, and UDP on the
loopback interface only; no builtin transport on other interfaces) and LOCALHOST
discovery, on the user's own ROS_DOMAIN_ID (0 when unset, as every ROS tool), and says
so in one line. A user's own profile (FASTRTPS_DEFAULT_PROFILES_FILE or
FASTDDS_DEFAULT_PROFILES_FILE) is taken as it is when it confines DDS the same way
(`profile_problems`: its default participant profile switches the builtin transports
off and every transport it uses is shared memory or bound to loopback addresses, and
no locator it names points elsewhere); any other profile is refused with the reason,
since Fast DDS falls back to UDP on every interface for whatever a profile leaves out.
A user's discovery range is theirs: with the transports confined, no range reaches
another machine. WFM_OPEN_NETWORK=1 opens the network on purpose: the environment is
taken as it is (docs/ros.md, "Network").
"""

from __future__ import annotations

import ipaddress
import os
import xml.etree.ElementTree as ElementTree
from collections.abc import Mapping, MutableMapping
from pathlib import Path

OPEN_NETWORK = "WFM_OPEN_NETWORK"
# In a checkout: config/ two levels above wfm_ros/runtime/.
SHIPPED_PROFILE = Path(__file__).resolve().parents[2] / "config" / "dds" / "loopback_only.xml"
PROFILE_VARIABLES = ("FASTRTPS_DEFAULT_PROFILES_FILE", "FASTDDS_DEFAULT_PROFILES_FILE")
FAST_DDS_RMW = "rmw_fastrtps_cpp"
MAX_DOMAIN_ID = 232  # the largest ROS_DOMAIN_ID rmw accepts on Linux (its port arithmetic)
MAX_PROFILE_BYTES = 1024 * 1024
# Transport kinds that never leave the machine, and those that do unless bound to loopback.
LOCAL_TRANSPORTS = {"SHM"}
IP_TRANSPORTS = {"UDPv4", "UDPv6", "TCPv4", "TCPv6"}


def _shipped_profile() -> Path:
    """The shipped profile: beside the package in a checkout, or installed with it."""
    if SHIPPED_PROFILE.is_file():
        return SHIPPED_PROFILE
    from wfm_ros.runtime.paths import resolve_config

    return Path(resolve_config("dds/loopback_only.xml"))


def confine(env: MutableMapping[str, str] = os.environ) -> tuple[list[str], str | None]:
    """Apply the rule to `env` (the process's environment by default): returns the
    problems that keep DDS from starting (empty when it may), and the line to log about
    what was set (None when nothing was)."""
    if env.get(OPEN_NETWORK) == "1":
        return [], None
    problems = []
    rmw = env.get("RMW_IMPLEMENTATION", FAST_DDS_RMW)
    if rmw != FAST_DDS_RMW:
        problems.append(f"RMW_IMPLEMENTATION={rmw}: only {FAST_DDS_RMW} is confined to this machine here")
    domain = env.get("ROS_DOMAIN_ID", "")
    if domain and not (domain.isdigit() and int(domain) <= MAX_DOMAIN_ID):
        problems.append(f"ROS_DOMAIN_ID={domain[:20]!r}: not a domain id (0 to {MAX_DOMAIN_ID})")
    given = [name for name in PROFILE_VARIABLES if env.get(name)]
    for name in given:
        problems += [f"{name}: {p}" for p in profile_problems(env[name])]
    if problems:
        return problems, None
    said = []
    if not given:
        env["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(_shipped_profile())
        said.append(f"shared memory and loopback only ({env['FASTRTPS_DEFAULT_PROFILES_FILE']})")
    if not env.get("ROS_AUTOMATIC_DISCOVERY_RANGE"):
        env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        said.append("discovery on localhost")
    if not said:
        return [], None
    return [], (f"DDS kept on this machine: {', '.join(said)}, domain {env.get('ROS_DOMAIN_ID') or 0}. To reach "
                f"other machines give a profile of your own in FASTRTPS_DEFAULT_PROFILES_FILE that confines DDS, or "
                f"set {OPEN_NETWORK}=1 to open it on purpose (docs/ros.md, Network)")


def network_problems(env: Mapping[str, str] = os.environ) -> list[str]:
    """What keeps `env` from the rule, without changing it (the profile as `confine`
    would apply it); empty when a process may start DDS."""
    return confine(dict(env))[0]


def refusal(name: str, problems: list[str]) -> str:
    return (f"{name}: refusing to start DDS: {'; '.join(problems)}. Unset the profile variable to use the shipped "
            f"loopback-only one, or set {OPEN_NETWORK}=1 to open the node to a network on purpose (docs/ros.md)")


def _loopback(address: str) -> bool:
    text = address.strip()
    if text in ("lo", "localhost"):
        return True
    try:
        return ipaddress.ip_address(text).is_loopback
    except ValueError:
        return False


def _multicast(address: str) -> bool:
    try:
        return ipaddress.ip_address(address.strip()).is_multicast
    except ValueError:
        return False


def _local(tag: str) -> str:
    """An element's tag without its XML namespace."""
    return tag.rsplit("}", 1)[-1]


def _find(element: ElementTree.Element, *path: str) -> list[ElementTree.Element]:
    """Descendants along `path` of local tag names, namespaces ignored."""
    found = [element]
    for name in path:
        found = [child for parent in found for child in parent if _local(child.tag) == name]
    return found


def profile_problems(path: str) -> list[str]:
    """Why the Fast DDS profile file at `path` would let DDS reach other machines (empty
    when it confines DDS to this one, as the shipped profile does)."""
    from wfm_core.safe_io import InputFileError, read_bytes

    try:
        data = read_bytes(path, MAX_PROFILE_BYTES)
    except InputFileError as exc:
        return [str(exc)]
    try:
        root = ElementTree.fromstring(data)
    except ElementTree.ParseError as exc:
        return [f"{path}: not an XML profile ({exc})"]
    if _local(root.tag) not in ("dds", "profiles"):
        return [f"{path}: not a Fast DDS profile (its root element is not <dds> or <profiles>)"]
    profiles = _find(root, "profiles") if _local(root.tag) == "dds" else [root]
    participants = [p for profile in profiles for p in _find(profile, "participant")]
    default = [p for p in participants if p.get("is_default_profile", "").strip().lower() == "true"]
    if len(default) != 1:
        return [f"{path}: {'no' if not default else 'more than one'} default participant profile "
                "(is_default_profile=\"true\"); Fast DDS would use UDP on every interface"]
    participant = default[0]
    problems = []
    builtin = [e.text or "" for e in _find(participant, "rtps", "useBuiltinTransports")]
    if not builtin or builtin[-1].strip().lower() != "false":
        problems.append(f"{path}: the default participant does not set <useBuiltinTransports>false: the builtin UDP "
                        "transport listens on every interface")
    descriptors = {}
    for profile in profiles:
        for d in _find(profile, "transport_descriptors", "transport_descriptor"):
            ids = _find(d, "transport_id")
            if ids and ids[0].text:
                descriptors[ids[0].text.strip()] = d
    used = [(e.text or "").strip() for e in _find(participant, "rtps", "userTransports", "transport_id")]
    if not used:
        problems.append(f"{path}: the default participant names no <userTransports>")
    for transport_id in used:
        described = descriptors.get(transport_id)
        if described is None:
            problems.append(f"{path}: transport {transport_id[:40]!r} is not described")
            continue
        kind = next(((e.text or "").strip() for e in _find(described, "type")), "")
        if kind in LOCAL_TRANSPORTS:
            continue
        if kind not in IP_TRANSPORTS:
            problems.append(f"{path}: transport {transport_id[:40]!r} of type {kind[:20]!r} is not one this check "
                            "knows to be local")
            continue
        allowed = [(e.text or "") for e in _find(described, "interfaceWhiteList", "address")] + \
                  [e.get("name", "") for e in _find(described, "interfaces", "allowlist", "interface")]
        if not allowed or not all(_loopback(a) for a in allowed):
            problems.append(f"{path}: {kind} transport {transport_id[:40]!r} is not bound to loopback addresses only "
                            "(its interfaceWhiteList)")
    for address in _find(participant, "rtps"):
        for element in address.iter():
            if _local(element.tag) == "address" and element.text and not (
                    _loopback(element.text) or _multicast(element.text)):
                problems.append(f"{path}: the default participant names a locator or peer at "
                                f"{element.text.strip()[:45]!r}, not on this machine")
    return problems


# ---- the effect: which sockets the process receives on ---------------------------------
# RTPS's well-known ports (the DDS-RTPS specification's defaults, which Fast DDS keeps
# when a profile it rejects leaves it on its builtin transport): port base PB, domain
# gain DG, participant gain PG, and the offsets d0 (discovery multicast), d1 (discovery
# unicast), d2 (user multicast), d3 (user unicast).
RTPS_PORTS = {"PB": 7400, "DG": 250, "PG": 2, "d0": 0, "d1": 10, "d2": 1, "d3": 11}
MAX_PARTICIPANTS = 120  # participant ids Fast DDS tries on one host


class NetworkRuleError(RuntimeError):
    """DDS receives off loopback though the rule says it must not (the message says where)."""


def dds_receive_ports(domain: int) -> set[int]:
    """The UDP ports a DDS participant of `domain` receives on by default."""
    p = RTPS_PORTS
    base = p["PB"] + p["DG"] * domain
    ports = {base + p["d0"], base + p["d2"]}
    for i in range(MAX_PARTICIPANTS):
        ports |= {base + p["d1"] + p["PG"] * i, base + p["d3"] + p["PG"] * i}
    return ports


def _socket_inodes(pid: str) -> set[str]:
    inodes = set()
    for fd in os.listdir(f"/proc/{pid}/fd"):
        try:
            target = os.readlink(f"/proc/{pid}/fd/{fd}")
        except OSError:  # closed meanwhile
            continue
        if target.startswith("socket:["):
            inodes.add(target[8:-1])
    return inodes


def _address(hex_address: str) -> tuple[ipaddress.IPv4Address | ipaddress.IPv6Address, int]:
    """An address of /proc/net/{udp,tcp}[6]: host-order words of hex, then the port."""
    ip, port = hex_address.split(":")
    raw = bytes.fromhex(ip)
    # Each 32-bit word is in the host's (little-endian) order.
    words = b"".join(raw[i:i + 4][::-1] for i in range(0, len(raw), 4))
    return ipaddress.ip_address(words), int(port, 16)


def receiving_off_loopback(domain: int, pid: str = "self") -> list[str]:
    """The process's sockets that take DDS traffic from other machines: UDP sockets on a
    DDS receive port of `domain` (dds_receive_ports) bound to an address that is not
    loopback (the wildcard included), and TCP sockets listening off loopback. Read from
    /proc: the process's socket descriptors and the kernel's socket tables."""
    inodes = _socket_inodes(pid)
    ports = dds_receive_ports(domain)
    found = []
    for table in ("udp", "udp6", "tcp", "tcp6"):
        try:
            lines = Path(f"/proc/{pid}/net/{table}").read_text().splitlines()[1:]
        except OSError:  # no IPv6 in this kernel or namespace
            continue
        for line in lines:
            fields = line.split()
            if len(fields) < 10 or fields[9] not in inodes:
                continue
            address, port = _address(fields[1])
            if address.is_loopback or (table.startswith("tcp") and fields[3] != "0A"):  # 0A: LISTEN
                continue
            if table.startswith("tcp") or port in ports:
                found.append(f"{table.upper()} {address}:{port}")
    return sorted(found)


def check_receiving(env: Mapping[str, str] = os.environ) -> None:
    """Raise NetworkRuleError if this process, DDS started, receives DDS traffic off
    loopback, unless the network was opened on purpose (WFM_OPEN_NETWORK=1): the check of
    the effect, after `confine` judged the profile."""
    if env.get(OPEN_NETWORK) == "1" or not Path("/proc/self/net/udp").exists():
        return
    domain = env.get("ROS_DOMAIN_ID", "")
    found = receiving_off_loopback(int(domain) if domain.isdigit() else 0)
    if found:
        raise NetworkRuleError(
            f"DDS receives off loopback ({', '.join(found[:4])}{' ...' if len(found) > 4 else ''}): the DDS profile "
            f"was not applied as given (Fast DDS falls back to UDP on every interface for a profile it rejects); "
            f"fix the profile, or set {OPEN_NETWORK}=1 to open the node to a network on purpose (docs/ros.md)")
