<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for the live check of ros2/test.sh only: @foxglove/ros2 discovers participants
     by multicast alone, so multicast is on, on the loopback interface, inside the network
     namespace the test creates (which holds no other interface: nothing leaves it). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
  </Domain>
</CycloneDDS>
