<?xml version="1.0" encoding="UTF-8"?>
<!-- The participant of a gbc discovery server, given to the Fast DDS discovery server (the program
     behind `fastdds discovery`, package fastdds-tools) with -x by deploy/discovery/gbc-discovery-server.
     The server id (-i: 0 primary, 1 backup), listening address and port (-l, -p) come from the
     command line; this file sets what the command line cannot:
      - SERVER protocol (without it, -x makes the tool start a SIMPLE participant, not a server);
      - the transport of the gbc participants (deploy/dds/cross_host.xml): UDPv4 only, no shared
        memory, 16 MB socket buffers;
      - a 5 s lease, as the clients'. The server drops a client that stays silent that long and
        tells the others. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>gbc_discovery_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>16777216</sendBufferSize>
        <receiveBufferSize>16777216</receiveBufferSize>
        <maxMessageSize>65500</maxMessageSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="gbc_discovery_server" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <leaseDuration><sec>5</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>gbc_discovery_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
