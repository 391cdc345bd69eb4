#pragma once
// See ../README (gloo-stub): declarations only.
#include <gloo/context.h>
