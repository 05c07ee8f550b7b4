#define BOOST_TEST_MODULE quadpart
#include <boost/test/unit_test.hpp>
