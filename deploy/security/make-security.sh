#!/usr/bin/env bash
# make-security.sh OUT_DIR [NAME:ROLE ...]: the DDS Security kit of an mcsp fleet (OMG DDS
# Security 1.1 builtin plugins as Cyclone DDS 0.10 ships them), made with openssl alone.
#
#   OUT_DIR/ca/identity_ca.{pem,key}      signs the identity certificates
#   OUT_DIR/ca/permissions_ca.{pem,key}   signs the governance and the permissions documents
#   OUT_DIR/governance.{xml,p7s}          how the domains are protected (one for the fleet)
#   OUT_DIR/NAME/cert.pem, key.pem        one identity (subject CN=NAME,O=mcsp)
#   OUT_DIR/NAME/permissions.{xml,p7s}    what that identity may publish and subscribe
#   OUT_DIR/NAME/security.xml             the CYCLONEDDS_URI fragment that turns it all on
#   OUT_DIR/ca/identity_ca.crl            the identities revoked so far (every host reads it)
#
# ROLE: coordinator, agent, solver (the fleet), observer (mcsp-record: reads mcsp/*, writes
# nothing), replayer (mcsp-replay: writes mcsp/*, reads nothing). Without NAME:ROLE arguments
# the three identities of a local fleet are made: coordinator:coordinator agent:agent
# solver:solver (what mcsp-plan --security DIR expects in DIR).
#
# Run it again on the same OUT_DIR to add identities (for a new host): the CAs and every
# existing identity are kept; --force makes the named identities (and the governance) anew,
# revoking the certificates they replace. --revoke NAME revokes an identity for good.
# A permissions.xml or governance.xml edited by hand, or removed (made anew from the role), is
# signed again on the next run.
set -euo pipefail

usage() {
  cat <<'EOF'
usage: make-security.sh [--force] [--revoke NAME]... [--days N] [--ca-days N]
                        [--install-dir DIR] OUT_DIR [NAME:ROLE ...]
  ROLE         coordinator | agent | solver | observer | replayer
  --force      make the named identities (key, certificate, permissions) and the governance
               anew, revoking the certificates replaced; the CAs are always kept (remove
               OUT_DIR/ca to make new ones)
  --revoke NAME
               put NAME's certificate on the revocation list (ca/identity_ca.crl) and move
               OUT_DIR/NAME to OUT_DIR/ca/revoked/; copy the list to every host and restart
  --days N     validity of new certificates and permissions grants (default 3650)
  --ca-days N  validity of new CAs (default 7300)
  --install-dir DIR
               where the kit will sit on the hosts, for the paths in NAME/security.xml
               (default OUT_DIR itself)
Without NAME:ROLE (and without --revoke): coordinator:coordinator agent:agent solver:solver.
EOF
}

die() { echo "make-security.sh: $*" >&2; exit 2; }

force=0
revoke=()
days=3650
ca_days=7300
install_dir=""
out=""
specs=()
while [ $# -gt 0 ]; do
  case "$1" in
    --force) force=1 ;;
    --revoke) [ $# -ge 2 ] || die "--revoke needs a NAME"; revoke+=("$2"); shift ;;
    --revoke=*) revoke+=("${1#--revoke=}") ;;
    --days) [ $# -ge 2 ] || die "--days needs a value"; days="$2"; shift ;;
    --days=*) days="${1#--days=}" ;;
    --ca-days) [ $# -ge 2 ] || die "--ca-days needs a value"; ca_days="$2"; shift ;;
    --ca-days=*) ca_days="${1#--ca-days=}" ;;
    --install-dir) [ $# -ge 2 ] || die "--install-dir needs a value"; install_dir="$2"; shift ;;
    --install-dir=*) install_dir="${1#--install-dir=}" ;;
    -h | --help) usage; exit 0 ;;
    -*) usage >&2; die "unknown option $1" ;;
    *) if [ -z "$out" ]; then out="$1"; else specs+=("$1"); fi ;;
  esac
  shift
done
[ -n "$out" ] || { usage >&2; exit 2; }
case "$days" in '' | *[!0-9]* | 0) die "--days: a positive number of days, not '$days'" ;; esac
case "$ca_days" in '' | *[!0-9]* | 0) die "--ca-days: a positive number of days, not '$ca_days'" ;; esac
if [ "${#specs[@]}" -eq 0 ] && [ "${#revoke[@]}" -eq 0 ]; then
  specs=(coordinator:coordinator agent:agent solver:solver)
fi
command -v openssl >/dev/null || die "openssl is not installed"

# The paths go into XML text and into CYCLONEDDS_URI (a comma-separated list in which Cyclone
# expands ${...}): refuse what would need quoting there rather than quote it.
path_ok() {
  case "$1" in
    *[\&\<\>\"\'\,\$\;[:space:]]* | '') return 1 ;;
  esac
  return 0
}

path_ok "$out" || die "OUT_DIR '$out': choose a path without spaces, quotes, '&<>,;\$'"
mkdir -p "$out"
out=$(cd "$out" && pwd -P)
path_ok "$out" || die "OUT_DIR '$out' (resolved): choose a path without spaces, quotes, '&<>,;\$'"
if [ -z "$install_dir" ]; then install_dir="$out"; fi
case "$install_dir" in /*) ;; *) die "--install-dir must be an absolute path" ;; esac
install_dir="${install_dir%/}"
path_ok "$install_dir" || die "--install-dir '$install_dir': no spaces, quotes, '&<>,;\$'"

# NAME:ROLE arguments, checked before anything is made. A NAME goes into the certificate
# subject, which Cyclone compares with the permissions' subject_name attribute by attribute,
# splitting on ',', '/' and '|': only letters, digits, '.', '_' and '-' are accepted.
name_ok() { [[ "$1" =~ ^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$ ]] && [ "$1" != ca ]; }
for name in "${revoke[@]+"${revoke[@]}"}"; do
  name_ok "$name" || die "--revoke '$name': not a NAME"
done
names=()
roles=()
for spec in "${specs[@]+"${specs[@]}"}"; do
  case "$spec" in *:*) ;; *) die "'$spec': expected NAME:ROLE" ;; esac
  name="${spec%%:*}"
  role="${spec#*:}"
  [ "$name" != ca ] || die "'ca' is the folder of the CAs, not a NAME"
  name_ok "$name" ||
    die "'$name': a NAME is 1 to 64 letters, digits, '.', '_' or '-' (starting with a letter or digit)"
  for gone in "${revoke[@]+"${revoke[@]}"}"; do
    [ "$gone" != "$name" ] || die "'$name' is both revoked and made; revoke first, then make it anew"
  done
  case "$role" in
    coordinator | agent | solver | observer | replayer) ;;
    *) die "'$spec': ROLE is coordinator, agent, solver, observer or replayer" ;;
  esac
  for seen in "${names[@]+"${names[@]}"}"; do
    [ "$seen" != "$name" ] || die "'$name' is given twice"
  done
  names+=("$name")
  roles+=("$role")
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Runs openssl quietly; shows what it said when it fails.
ossl() {
  if ! openssl "$@" >"$work/openssl.log" 2>&1; then
    cat "$work/openssl.log" >&2
    die "openssl $1 failed"
  fi
}

# Extensions for the CAs and the identities (no dependency on the host's openssl.cnf).
cat >"$work/openssl.cnf" <<'EOF'
[ req ]
distinguished_name = req_dn
prompt = no
[ req_dn ]
[ ca_ext ]
basicConstraints = critical, CA:TRUE
keyUsage = critical, keyCertSign, cRLSign
subjectKeyIdentifier = hash
# The permissions CA signs the S/MIME documents itself: PKCS7_verify (in Cyclone as in
# openssl smime -verify) checks the signer for the S/MIME signing purpose, which needs
# digitalSignature once a keyUsage is present.
[ signing_ca_ext ]
basicConstraints = critical, CA:TRUE
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
[ identity_ext ]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid
EOF

new_key() {  # EC P-256, 0600 from the start
  (umask 077 && ossl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1")
  chmod 0600 "$1"
}

serial() { echo "0x$(openssl rand -hex 15)"; }

ca_dir="$out/ca"
mkdir -p "$ca_dir"
chmod 0700 "$ca_dir"

made=()
kept=()

# make_ca BASENAME "COMMON NAME" EXTENSIONS: a self-signed CA, or the existing one.
make_ca() {
  local key="$ca_dir/$1.key" pem="$ca_dir/$1.pem"
  if [ -e "$key" ] || [ -e "$pem" ]; then
    if [ ! -s "$key" ] || [ ! -s "$pem" ]; then
      die "$ca_dir/$1: only one of .pem and .key is there; restore the other or remove both"
    fi
    # The key must be the certificate's, or every signature made with it fails later.
    [ "$(openssl pkey -in "$key" -pubout 2>/dev/null)" = \
      "$(openssl x509 -in "$pem" -noout -pubkey 2>/dev/null)" ] ||
      die "$key does not belong to $pem"
    chmod 0600 "$key"
    kept+=("ca/$1")
    return
  fi
  new_key "$key"
  ossl req -config "$work/openssl.cnf" -new -x509 -key "$key" -sha256 -days "$ca_days" \
    -set_serial "$(serial)" -subj "/O=mcsp/CN=$2" -extensions "$3" -out "$pem"
  chmod 0644 "$pem"
  made+=("ca/$1")
}

make_ca identity_ca "mcsp identity CA" ca_ext
make_ca permissions_ca "mcsp permissions CA" signing_ca_ext

# The revocation list of the identity CA. Cyclone (Authentication/CRL) checks every
# certificate, its own and its peers', against it: a revoked identity cannot start, and no host
# that holds the new list completes a handshake with it. openssl keeps the revoked serials in
# ca/index.txt. The list is valid as long as a new CA (--ca-days): an expired list would fail
# every handshake.
crl="$ca_dir/identity_ca.crl"
touch "$ca_dir/index.txt"
cat >"$work/ca.cnf" <<EOF
[ ca ]
default_ca = identity_ca
[ identity_ca ]
database = $ca_dir/index.txt
default_md = sha256
default_crl_days = $ca_days
EOF
crl_stale=0
[ -s "$crl" ] || crl_stale=1

# revoke_cert CERT: its serial onto the list (once).
revoke_cert() {
  local serial
  serial=$(openssl x509 -in "$1" -noout -serial | sed 's/^serial=//')
  if awk -F'\t' -v s="$serial" '$1 == "R" && toupper($4) == toupper(s) { found = 1 } END { exit !found }' \
    "$ca_dir/index.txt"; then
    return
  fi
  ossl ca -config "$work/ca.cnf" -revoke "$1" -keyfile "$ca_dir/identity_ca.key" \
    -cert "$ca_dir/identity_ca.pem"
  crl_stale=1
}

for name in "${revoke[@]+"${revoke[@]}"}"; do
  dir="$out/$name"
  [ -s "$dir/cert.pem" ] || die "--revoke $name: there is no $dir/cert.pem"
  serial=$(openssl x509 -in "$dir/cert.pem" -noout -serial | sed 's/^serial=//')
  revoke_cert "$dir/cert.pem"
  mkdir -p "$ca_dir/revoked"
  rm -f "$dir/key.pem" # worthless now; the certificate stays for the record
  rm -rf "$ca_dir/revoked/$name-$serial"
  mv "$dir" "$ca_dir/revoked/$name-$serial"
  made+=("revoked $name (serial $serial; its files are in ca/revoked/$name-$serial)")
done

# smime_sign XML P7S: S/MIME (multipart/signed, text) by the permissions CA, when the signed
# copy is missing or older than the document or the CA certificate.
smime_sign() {
  if [ "$force" -eq 0 ] && [ -s "$2" ] && [ "$2" -nt "$1" ] && [ "$2" -nt "$ca_dir/permissions_ca.pem" ]; then
    return 1
  fi
  ossl smime -sign -text -in "$1" -out "$2" -signer "$ca_dir/permissions_ca.pem" \
    -inkey "$ca_dir/permissions_ca.key"
  chmod 0644 "$2"
  return 0
}

# Cyclone 0.10's governance and permissions parsers refuse a domain id above 230 (the whole
# document then fails to load), although DDS itself allows 0..232.
domain_min=0
domain_max=230

governance="$out/governance.xml"
if [ "$force" -eq 1 ] || [ ! -s "$governance" ]; then
  cat >"$governance" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- mcsp fleet governance (OMG DDS Security 1.1, omg_shared_ca_governance.xsd), signed by the
     permissions CA into governance.p7s. Every participant of the fleet must hold a signed copy
     of this same document.

     Only authenticated participants whose permissions allow them to join are matched; their
     discovery and liveliness traffic is encrypted. Every topic needs a grant to be read or
     written: the fleet's topics (mcsp/*) by the roles' permissions, and any other topic (*) is
     under access control too, so with <default>DENY</default> no unknown topic is free.

     rtps_protection_kind NONE: every mcsp submessage is already encrypted and authenticated
     (metadata ENCRYPT) and so is its payload (data ENCRYPT), and discovery and liveliness are
     ENCRYPT; protecting whole RTPS messages on top would run the crypto a second time on
     every datagram (heartbeats and acks included) for nothing the per-submessage protection
     leaves open beyond traffic analysis. SIGN or ENCRYPT there is a one-line change, the same
     on every host.

     Domains 0..230: Cyclone 0.10 does not parse a larger id in this document. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range>
          <min>$domain_min</min>
          <max>$domain_max</max>
        </id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>mcsp/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
  chmod 0644 "$governance"
  made+=("governance.xml")
fi
if smime_sign "$governance" "$out/governance.p7s"; then made+=("governance.p7s"); fi

# topics_xml TOPIC...: a <topics> list.
topics_xml() {
  local indent="            " t
  echo "          <topics>"
  for t in "$@"; do echo "$indent<topic>$t</topic>"; done
  echo "          </topics>"
}

# rules_xml ROLE: the <publish>/<subscribe> criteria of a role. The topics and the endpoints
# are those of transport/fleet_participant.cc (FleetEndpoints::Coordinator / ::Worker); every
# endpoint a process creates must be allowed or it fails to start. Everyone may read
# mcsp/plan_progress and mcsp/plan.
rules_xml() {
  case "$1" in
    coordinator)
      echo "        <publish>"
      topics_xml mcsp/scenario mcsp/solve_request mcsp/plan_progress mcsp/plan
      echo "        </publish>"
      echo "        <subscribe>"
      topics_xml mcsp/solve_result mcsp/worker_status mcsp/plan_progress mcsp/plan
      echo "        </subscribe>"
      ;;
    agent | solver)
      echo "        <publish>"
      topics_xml mcsp/solve_result mcsp/worker_status
      echo "        </publish>"
      echo "        <subscribe>"
      topics_xml mcsp/scenario mcsp/solve_request mcsp/plan_progress mcsp/plan
      echo "        </subscribe>"
      ;;
    observer)
      # mcsp-record subscribes in partition "*" (every partition, the default one included);
      # the pattern "*" in the grant covers that and the default partition.
      echo "        <subscribe>"
      topics_xml "mcsp/*"
      echo "          <partitions>"
      echo "            <partition>*</partition>"
      echo "          </partitions>"
      echo "        </subscribe>"
      ;;
    replayer)
      # mcsp-replay writes in the partitions it recorded: any partition. This identity can
      # feed a fleet requests and scenarios like a coordinator; use it on replay domains.
      echo "        <publish>"
      topics_xml "mcsp/*"
      echo "          <partitions>"
      echo "            <partition>*</partition>"
      echo "          </partitions>"
      echo "        </publish>"
      ;;
  esac
}

write_permissions() {  # NAME ROLE FILE
  local not_before not_after
  # A day's margin before now, for hosts whose clocks lag this one.
  not_before=$(date -u -d "-1 day" +%Y-%m-%dT%H:%M:%SZ)
  not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%SZ)
  cat >"$3" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- mcsp permissions of identity $1 (role $2), OMG DDS Security 1.1
     (omg_shared_ca_permissions.xsd), signed by the permissions CA into permissions.p7s.
     The subject_name is the certificate's subject; Cyclone compares the two attribute by
     attribute. Edit and run make-security.sh again to sign the change. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="mcsp_$1">
      <subject_name>CN=$1,O=mcsp</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range>
            <min>$domain_min</min>
            <max>$domain_max</max>
          </id_range>
        </domains>
$(rules_xml "$2")
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  chmod 0644 "$3"
}

write_security_xml() {  # NAME ROLE FILE
  local base="$install_dir"
  cat >"$3" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- DDS Security for mcsp identity $1 (role $2): one more fragment of CYCLONEDDS_URI after
     the network profile, e.g.
       CYCLONEDDS_URI="file://\$PWD/deploy/cyclonedds/lan-multicast.xml,file://$base/$1/security.xml"
     The paths below are where the kit sits on the host ($base). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <Security>
      <Authentication>
        <Library path="dds_security_auth" initFunction="init_authentication"
                 finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:$base/ca/identity_ca.pem</IdentityCA>
        <IdentityCertificate>file:$base/$1/cert.pem</IdentityCertificate>
        <PrivateKey>file:$base/$1/key.pem</PrivateKey>
        <CRL>file:$base/ca/identity_ca.crl</CRL>
      </Authentication>
      <Cryptographic>
        <Library path="dds_security_crypto" initFunction="init_crypto"
                 finalizeFunction="finalize_crypto"/>
      </Cryptographic>
      <AccessControl>
        <Library path="dds_security_ac" initFunction="init_access_control"
                 finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$base/ca/permissions_ca.pem</PermissionsCA>
        <Governance>file:$base/governance.p7s</Governance>
        <Permissions>file:$base/$1/permissions.p7s</Permissions>
      </AccessControl>
    </Security>
  </Domain>
</CycloneDDS>
EOF
  chmod 0644 "$3"
}

for i in "${!names[@]}"; do
  name="${names[$i]}"
  role="${roles[$i]}"
  dir="$out/$name"
  mkdir -p "$dir"
  chmod 0755 "$dir"
  fresh=0
  if [ "$force" -eq 1 ] || { [ ! -e "$dir/cert.pem" ] && [ ! -e "$dir/key.pem" ]; }; then
    fresh=1
  else
    if [ ! -s "$dir/cert.pem" ] || [ ! -s "$dir/key.pem" ]; then
      die "$dir: only one of cert.pem and key.pem is there; --force makes the identity anew"
    fi
    if [ -s "$dir/role" ] && [ "$(cat "$dir/role")" != "$role" ]; then
      die "$name exists with role $(cat "$dir/role"), not $role; --force makes it anew"
    fi
    openssl verify -CAfile "$ca_dir/identity_ca.pem" "$dir/cert.pem" >/dev/null 2>&1 ||
      die "$dir/cert.pem is not signed by $ca_dir/identity_ca.pem (or has expired); --force makes it anew"
  fi
  if [ "$fresh" -eq 1 ]; then
    # A certificate replaced by --force is revoked: its key may be what prompted the renewal.
    if [ -s "$dir/cert.pem" ] &&
      openssl verify -CAfile "$ca_dir/identity_ca.pem" "$dir/cert.pem" >/dev/null 2>&1; then
      revoke_cert "$dir/cert.pem"
    fi
    new_key "$dir/key.pem"
    ossl req -config "$work/openssl.cnf" -new -key "$dir/key.pem" -subj "/O=mcsp/CN=$name" \
      -out "$work/$name.csr"
    ossl x509 -req -in "$work/$name.csr" -CA "$ca_dir/identity_ca.pem" \
      -CAkey "$ca_dir/identity_ca.key" -set_serial "$(serial)" -sha256 -days "$days" \
      -extfile "$work/openssl.cnf" -extensions identity_ext -out "$dir/cert.pem"
    chmod 0644 "$dir/cert.pem"
    echo "$role" >"$dir/role"
    write_permissions "$name" "$role" "$dir/permissions.xml"
    made+=("$name ($role): key, certificate, permissions")
  else
    [ -s "$dir/role" ] || echo "$role" >"$dir/role"
    if [ ! -s "$dir/permissions.xml" ]; then
      write_permissions "$name" "$role" "$dir/permissions.xml"
      made+=("$name/permissions.xml")
    else
      kept+=("$name")
    fi
  fi
  if smime_sign "$dir/permissions.xml" "$dir/permissions.p7s"; then made+=("$name/permissions.p7s"); fi
  write_security_xml "$name" "$role" "$dir/security.xml"
done

if [ "$crl_stale" -eq 1 ]; then
  ossl ca -config "$work/ca.cnf" -gencrl -keyfile "$ca_dir/identity_ca.key" \
    -cert "$ca_dir/identity_ca.pem" -out "$crl"
  chmod 0644 "$crl"
  made+=("ca/identity_ca.crl ($(grep -c '^R' "$ca_dir/index.txt" || true) revoked)")
fi

echo "DDS Security kit in $out"
[ "${#made[@]}" -eq 0 ] || printf '  made:  %s\n' "${made[@]}"
[ "${#kept[@]}" -eq 0 ] || printf '  kept:  %s\n' "${kept[@]}"
cat <<EOF

SECRET: $ca_dir/identity_ca.key and $ca_dir/permissions_ca.key sign new identities and
  permissions: keep them on this machine (better offline), never on a fleet host. Each
  NAME/key.pem belongs on its own host only.
Every host needs: ca/identity_ca.pem ca/identity_ca.crl ca/permissions_ca.pem governance.p7s
  (public; after a revocation, copy ca/identity_ca.crl again everywhere and restart).
EOF
[ "${#names[@]}" -eq 0 ] || cat <<EOF
Each identity NAME needs on its host: NAME/cert.pem NAME/key.pem NAME/permissions.p7s
  NAME/security.xml, at $install_dir (the paths in security.xml), e.g.
EOF
for i in "${!names[@]}"; do
  name="${names[$i]}"
  echo "    ${name} (${roles[$i]}): tar -C $out -cf - ca/identity_ca.pem ca/identity_ca.crl ca/permissions_ca.pem governance.p7s" \
    "$name/cert.pem $name/key.pem $name/permissions.p7s $name/security.xml" \
    "| ssh HOST 'mkdir -p $install_dir && tar -C $install_dir -xf -'"
done
cat <<EOF
Turn it on per process: CYCLONEDDS_URI="file://PROFILE.xml,file://$install_dir/NAME/security.xml"
EOF
