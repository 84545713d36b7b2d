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
      <MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
