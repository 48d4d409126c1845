// SimbodyIntegrationPeer for the oracle tests (members in SimbodyIntegrationPeerImpl.h).
#include "tests/oracle/simbody/SimbodyIntegrationPeerImpl.h"
