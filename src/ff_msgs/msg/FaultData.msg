# Data attached to a fault. Field for field Astrobee's ff_msgs/FaultData.

uint8 DATA_TYPE_FLOAT   = 0   # data in f
uint8 DATA_TYPE_INT     = 1   # data in i
uint8 DATA_TYPE_STRING  = 2   # data in s

string key        # what the data is (at most 32 characters)

uint8 data_type   # which of f, i, s holds the value

float32 f         # value, data_type 0
int32 i           # value, data_type 1
string s          # value, data_type 2
