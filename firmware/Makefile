# sign_hand servo board firmware: plain avr-gcc (Debian's gcc-avr + avr-libc), no Arduino core.
#
#   make                 both images, with their memory report (avr-size)
#   make hand | wrist    one image
#   make BUILD=dir       put the objects and images there (default: build/)
#   make flash-hand PORT=/dev/ttyACM0     (avrdude, Uno/Nano bootloader; see README.md)
#
# The protocol code is shared with the host library: board_protocol.cpp is compiled from the
# package's source tree, never copied.
MCU      ?= atmega328p
F_CPU    ?= 16000000UL
BUILD    ?= build
PORT     ?= /dev/ttyACM0
PROGRAMMER ?= arduino
UPLOAD_BAUD ?= 115200

ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/..)
# The portable protocol code, in the actuate library.
PROTOCOL_INC := $(ROOT)/actuate/include
PROTOCOL_SRC := $(ROOT)/actuate/src/board_protocol.cpp

CXX  := avr-g++
OBJCOPY := avr-objcopy
SIZE := avr-size
CXXFLAGS := -mmcu=$(MCU) -DF_CPU=$(F_CPU) -Os -std=gnu++11 -Wall -Wextra -Werror \
  -fno-exceptions -fno-rtti -fno-threadsafe-statics -ffunction-sections -fdata-sections \
  -I$(PROTOCOL_INC) -I$(ROOT)/firmware/src
LDFLAGS := -mmcu=$(MCU) -Wl,--gc-sections

SOURCES := $(wildcard $(ROOT)/firmware/src/*.cpp) $(PROTOCOL_SRC)
HEADERS := $(wildcard $(ROOT)/firmware/src/*.h) $(wildcard $(PROTOCOL_INC)/sign_hand/actuate/board_protocol.h)

.PHONY: all hand wrist clean flash-hand flash-wrist
all: hand wrist
hand: $(BUILD)/sign_hand_hand.hex
wrist: $(BUILD)/sign_hand_wrist.hex

# One object directory per board: the board define changes every object.
define board_rules
$(BUILD)/$(1)/%.o: $(ROOT)/firmware/src/%.cpp $(HEADERS)
	@mkdir -p $$(@D)
	$(CXX) $(CXXFLAGS) -DSIGN_HAND_BOARD_$(2) -c $$< -o $$@
$(BUILD)/$(1)/board_protocol.o: $(PROTOCOL_SRC) $(HEADERS)
	@mkdir -p $$(@D)
	$(CXX) $(CXXFLAGS) -DSIGN_HAND_BOARD_$(2) -c $$< -o $$@
$(BUILD)/sign_hand_$(1).elf: $(addprefix $(BUILD)/$(1)/,$(notdir $(SOURCES:.cpp=.o)))
	$(CXX) $(LDFLAGS) $$^ -o $$@
	@echo "memory use of $$@ ($(MCU)):"
	@$(SIZE) --format=avr --mcu=$(MCU) $$@ | grep -E "Program|Data|EEPROM"
endef
$(eval $(call board_rules,hand,HAND))
$(eval $(call board_rules,wrist,WRIST))

$(BUILD)/%.hex: $(BUILD)/%.elf
	$(OBJCOPY) -O ihex -R .eeprom $< $@

$(BUILD)/%.eep: $(BUILD)/%.elf
	$(OBJCOPY) -O ihex -j .eeprom --change-section-lma .eeprom=0 $< $@

flash-hand: $(BUILD)/sign_hand_hand.hex
	avrdude -p m328p -c $(PROGRAMMER) -P $(PORT) -b $(UPLOAD_BAUD) -D -U flash:w:$<:i
flash-wrist: $(BUILD)/sign_hand_wrist.hex
	avrdude -p m328p -c $(PROGRAMMER) -P $(PORT) -b $(UPLOAD_BAUD) -D -U flash:w:$<:i

clean:
	rm -rf $(BUILD)
