<?xml version="1.0" encoding="UTF-8"?>
<!-- mcsp over a LAN with multicast discovery: start the coordinator and workers on any hosts
     of the subnet with the same domain id and tag. Pin the interface (MCSP_INTERFACE, default
     eth0) so that Cyclone never picks docker0 or a VPN. A 2 s lease notices a lost host in about 2 s. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="${MCSP_INTERFACE:-eth0}"/></Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
    <Discovery>
      <Tag>${MCSP_TAG:-mcsp}</Tag>
      <LeaseDuration>2s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
