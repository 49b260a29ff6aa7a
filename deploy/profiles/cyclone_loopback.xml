<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS 0.10 configuration that talks to MACT's Fast DDS processes on
  THIS host only (the counterpart of default.xml; used by cyclone_count and the
  interop tests). Select it with
    CYCLONEDDS_URI=file://$PWD/deploy/profiles/cyclone_loopback.xml

  Network rule: the loopback interface only, no multicast at all; discovery is
  unicast to 127.0.0.1.

  Discovery: both sides use the RTPS port mapping (7400 + 250 * domain + 10 +
  2 * participant index for unicast discovery, + 11 for data). default.xml
  makes Fast DDS ping participant ids 0..31 on 127.0.0.1; here a Peer without
  a port makes Cyclone ping indices 0..MaxAutoParticipantIndex - 1 (0..31: the
  maximum itself is not pinged, seen in Cyclone's trace), and ParticipantIndex
  auto binds Cyclone's own discovery socket to the first free index, where
  Fast DDS looks for it. Fast DDS and Cyclone skip each other's ports (both
  take the next free index). Cyclone's default index, "none", would use a
  random port that Fast DDS never pings. Cyclone 0.10 binds its UDP sockets to
  0.0.0.0 (ss shows it) but announces and sends to 127.0.0.1 only.

  Cyclone's shared memory (iceoryx) is off by default and does not interoperate
  with Fast DDS's: Cyclone and Fast DDS meet over UDP on 127.0.0.1.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1" multicast="false" />
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1" />
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
