<?xml version="1.0" encoding="UTF-8"?>
<!-- ddslam discovery profile "lan" for Cyclone DDS 0.10: the default network interface with
     multicast discovery, as ROS 2 uses out of the box. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
    </General>
  </Domain>
</CycloneDDS>
