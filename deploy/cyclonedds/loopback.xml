<?xml version="1.0" encoding="UTF-8"?>
<!-- mcsp on one machine (local fleet, CI, tests): loopback only, unicast discovery.
     ParticipantIndex=auto is needed with AllowMulticast=false, or nothing is discovered;
     MaxAutoParticipantIndex must exceed the DDS processes per host (several fleets may run
     side by side in tests). A 2 s lease notices a killed worker in about 2 s. The tag that
     keeps runs apart is added by the processes (- -tag) or by MCSP_TAG here. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers><Peer Address="127.0.0.1"/></Peers>
      <Tag>${MCSP_TAG:-mcsp}</Tag>
      <LeaseDuration>2s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
