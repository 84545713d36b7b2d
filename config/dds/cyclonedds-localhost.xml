<?xml version="1.0" encoding="UTF-8"?>
<!-- ddslam discovery profile "localhost" for Cyclone DDS 0.10: loopback only, no multicast,
     unicast discovery of every participant index on this host. Embedded in every ddslam binary;
     external tools use it with CYCLONEDDS_URI=file://$PWD/config/dds/cyclonedds-localhost.xml -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- Ten robot graphs of six processes each on one domain (docs/multi_robot.md) need more than 60.
           119 is the most a domain holds: a domain's ports are 250 apart and index i uses 7410 + 2i
           and 7411 + 2i above its base, so a larger index reaches into the next domain's ports, and
           the next domain's participants would discover this one's (seen with 128). -->
      <MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
