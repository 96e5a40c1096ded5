<?xml version="1.0" encoding="UTF-8"?>
<!-- gbc on several hosts, without a discovery server: the participant profile every service and
     tool uses when FASTRTPS_DEFAULT_PROFILES_FILE points here (with SKIP_DEFAULT_XML_FILE=1).
     Discovery is Fast DDS' SIMPLE protocol (SPDP multicast on 239.255.0.1): the hosts must share
     a multicast-capable LAN. Where multicast is filtered or the hosts are many, use the
     discovery-server client profile instead (deploy/discovery/client.xml.in; same transport).

     Transport: UDPv4 only, on every interface.
      - No shared memory: it cannot cross hosts, and on a host shared by several services a
        mixed SHM+UDP profile makes a local-only problem look like a network one.
      - Why UDP and not TCPv4: Fast DDS 2.9 has no large-data builtin; its TCPv4 transport needs
        a listening port configured by hand per participant (so per service instance) and
        carries all of a peer pair's traffic on one connection, where a 10 MB sample holds up the
        heartbeats behind it. On a LAN, RELIABLE UDP with large socket buffers moves a
        200k-vertex mesh (~10 MB: a MeshRequest of 200k vertices and 400k triangles is 7.2 MB,
        its SegmentedMesh more) as ~160 DATA_FRAG datagrams and re-sends only the fragments a
        reader NACKs. Configure TCPv4 by hand for WAN links or lossy networks.
      - maxMessageSize 65500 (the UDP maximum): the fewest datagrams per sample; the kernel
        splits each into MTU-sized IP fragments.
      - Socket buffers of 16 MB: a whole 10 MB sample fits in the receive buffer while the
        reader's thread is busy, instead of overflowing after ~3 datagrams with the 212 KB
        Linux default. The kernel caps them at net.core.rmem_max / wmem_max: install
        deploy/dds/90-gbc-udp-buffers.conf in /etc/sysctl.d (deploy/systemd/install.sh does).
     Participant lease 5 s (announced every second; Fast DDS' default is 20 s): a vanished host's
     endpoints go within seconds; gbc's own takeover works from ServiceStatus heartbeats
     (--stale-ms) and does not wait for the lease.
     Firewall: UDP 7400 + 250 * domain (multicast discovery on 239.255.0.1) and 7410 + 250 * domain + 2 * i,
     7411 + 250 * domain + 2 * i (unicast, participant i of the host) must pass between the hosts. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>gbc_cross_host_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>16777216</sendBufferSize>
        <receiveBufferSize>16777216</receiveBufferSize>
        <maxMessageSize>65500</maxMessageSize>
        <!-- On a host with several networks, list the interface addresses gbc may use:
        <interfaceWhiteList><address>192.168.10.21</address></interfaceWhiteList> -->
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="gbc_cross_host_participant" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <leaseDuration><sec>5</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>gbc_cross_host_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
