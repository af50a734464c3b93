<?xml version="1.0" encoding="UTF-8"?>
<!-- mcsp across hosts without multicast (cloud, VPN, Kubernetes without a multicast CNI).
     The peers are appended as one more fragment of CYCLONEDDS_URI, every host listed:
       export CYCLONEDDS_URI="file://$PWD/deploy/cyclonedds/unicast-peers.xml,<Discovery><Peers><Peer Address='10.0.0.1'/><Peer Address='10.0.0.2'/></Peers></Discovery>"
     ParticipantIndex=auto is mandatory here: with the 0.10 default (none) ports are random
     and nothing is discovered. MaxAutoParticipantIndex must exceed the DDS processes per
     host. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="${MCSP_INTERFACE:-eth0}"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Tag>${MCSP_TAG:-mcsp}</Tag>
      <LeaseDuration>2s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
