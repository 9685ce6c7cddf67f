<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS profile for every wfm process: DDS traffic stays on this machine.
     Shared memory between processes, and UDP on the loopback interface only; the
     builtin transports (UDP on every interface) are switched off, so no socket is bound
     to a non-loopback address and a host on the LAN cannot reach the nodes even when
     it names this machine as a static peer. Loaded by scripts/env.sh through
     FASTRTPS_DEFAULT_PROFILES_FILE. To open the nodes to a robot's network on purpose,
     see docs/ros.md ("Opening the nodes to a network"). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>wfm_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>wfm_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="wfm_loopback_only" is_default_profile="true">
      <rtps>
        <!-- A participant answers a newcomer's first announcement once, and that answer
             is at times lost (the newcomer is still setting up); the newcomer then waits
             for the next periodic announcement, 3 s apart by default: a node started
             beside a running controller got its first force 0.05 s or 1.5-2.8 s after it
             was serving. Every 0.25 s bounds that wait, for 0.4 % of a core per idle
             participant among four (docs/performance.md, "Start-up"). -->
        <builtin>
          <discovery_config>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>wfm_shm</transport_id>
          <transport_id>wfm_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
    <!-- Reliable writers announce what they sent every 100 ms instead of every 3 s, so
         the last message of a rarely used topic (a replay's final trial marker) is
         acknowledged in a tenth of a second, not after a 3 s heartbeat period. -->
    <data_writer profile_name="wfm_writer" is_default_profile="true">
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
    </data_writer>
  </profiles>
</dds>
