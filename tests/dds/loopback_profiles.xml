<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS profiles for gbc's tests: loopback UDP only (no shared memory, no other interface),
     loaded through FASTRTPS_DEFAULT_PROFILES_FILE with SKIP_DEFAULT_XML_FILE=1 so that no
     DEFAULT_FASTRTPS_PROFILES.xml lying around in a working directory changes a test. A 3 s
     participant lease, as deploy/dds/local.xml, so that a killed service is noticed in seconds. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>gbc_test_loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="gbc_test_participant" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>gbc_test_loopback_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
