<?xml version="1.0" encoding="UTF-8"?>
<!-- ddslam discovery profiles for Fast DDS 2.9. Embedded in every ddslam binary; external tools
     use them with FASTRTPS_DEFAULT_PROFILES_FILE=$PWD/config/dds/fastdds.xml (the localhost profile
     is also marked as the default participant profile).
     Both profiles use UDPv4 only (no shared-memory transport, so a killed process leaves no files
     in /dev/shm). Endpoint QoS (reliability, history, the 100 ms heartbeat) is set in code from the
     one QoS table, components/transport/src/qos.cpp. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>ddslam_udp_localhost</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- probe participant ids 0..119 on this host, as Cyclone's MaxAutoParticipantIndex: ten robot
             graphs of six processes each on one domain (docs/multi_robot.md); more would probe the
             next domain's ports (250 apart, id i at 7410 + 2i and 7411 + 2i) -->
        <maxInitialPeersRange>120</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>ddslam_udp_lan</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="ddslam_localhost" is_default_profile="true">
      <rtps>
        <builtin>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
        <userTransports>
          <transport_id>ddslam_udp_localhost</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <participant profile_name="ddslam_lan">
      <rtps>
        <userTransports>
          <transport_id>ddslam_udp_lan</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
