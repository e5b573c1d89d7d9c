find_package(OpenSSL REQUIRED)
vrpc_module(vrpc_common OpenSSL::Crypto)
