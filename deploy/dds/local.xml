<?xml version="1.0" encoding="UTF-8"?>
<!-- gbc on one host: the participant profile every service and tool uses when
     FASTRTPS_DEFAULT_PROFILES_FILE points here (deploy/run.sh does). Shared memory with a segment
     well above the largest sample (a 200k-vertex mesh is ~10 MB; the default 512 KB segment would
     cut it into hundreds of pieces), UDPv4 on the loopback interface for discovery and as the
     fallback. A participant lease of 3 s (Fast DDS' default is 20 s) so that a killed service's
     endpoints disappear within seconds; gbc's own takeover works from heartbeats (--stale-ms). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>gbc_shm</transport_id>
        <type>SHM</type>
        <segment_size>67108864</segment_size>
        <maxMessageSize>16777216</maxMessageSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>gbc_loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="gbc_local_participant" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>gbc_shm</transport_id>
          <transport_id>gbc_loopback_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
