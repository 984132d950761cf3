// study: may include physics
#pragma once
