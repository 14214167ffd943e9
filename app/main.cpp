#include "application.h"

int main(int argc, char **argv)
{
    return gw::app::run(argc, argv);
}
