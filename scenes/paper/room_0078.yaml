format: pipetool/scene-1
name: room_0078
cell: 0.1
room: [7.0, 6.3, 3.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.8]
- kind: column
  min: [0.0, 5.9, 0.0]
  max: [0.4, 6.3, 3.8]
- kind: column
  min: [6.6, 0.0, 0.0]
  max: [7.0, 0.4, 3.8]
- kind: column
  min: [6.6, 5.9, 0.0]
  max: [7.0, 6.3, 3.8]
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [7.0, 0.3, 3.8]
  role: main
- kind: beam
  min: [0.0, 6.0, 3.2]
  max: [7.0, 6.3, 3.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [0.3, 6.3, 3.8]
  role: main
- kind: beam
  min: [6.7, 0.0, 3.2]
  max: [7.0, 6.3, 3.8]
  role: main
- kind: beam
  min: [0.0, 2.6, 3.5]
  max: [7.0, 2.8, 3.8]
  role: secondary
- kind: beam
  min: [0.0, 5.0, 3.5]
  max: [7.0, 5.2, 3.8]
  role: secondary
pipes:
- id: p1
  start: [4.85, 6.3, 2.95]
  end: [2.25, 0.0, 1.05]
  diameter: 0.1
